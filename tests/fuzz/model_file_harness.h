#pragma once

// The harness for one model file: read the fuzzer's bytes as that file on top of the parts of the base
// model it refers to; whatever reads must be valid, must write back and read back to the same thing
// (the writers and the readers agree), and goes through the model checks.
#include <string>

#include "fuzz_support.h"
#include "plucker/base/status.h"
#include "plucker/colmap/scene/model_checks.h"

namespace plucker::fuzz {

// `prepare` sets up what the file refers to (from the base model); `read` reads a file into a model;
// `write` serialises the part the file holds; `same` compares that part.
template <typename Prepare, typename Read, typename Write, typename Same>
int FuzzModelFile(const char* name, const uint8_t* data, size_t size, Prepare&& prepare, Read&& read, Write&& write,
                  Same&& same) {
  static const colmap::Reconstruction base = BaseModel();
  colmap::Reconstruction model;
  prepare(base, &model);
  if (!read(WriteFile(name, data, size), &model).ok()) return 0;
  // The checks must not crash, whatever they say.
  (void)colmap::ValidateReconstruction(model);
  (void)colmap::CheckModelForComputation(model);
  colmap::Reconstruction again;
  prepare(base, &again);
  const Status reread = read(WriteFile(std::string("again.") + name, write(model)), &again);
  Require(reread.ok(), "what the reader accepted, written back, reads again");
  Require(same(model, again), "written back and read again, it is the same");
  return 0;
}

}  // namespace plucker::fuzz
