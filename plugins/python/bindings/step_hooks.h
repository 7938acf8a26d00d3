#pragma once

// What the Python steps (triangulate, refine, detect_lines, match_lines, map_lines) tell while they run:
//   progress(stage, done, total)  e.g. ("triangulate lines", 120, 400); None: plucker's logger, a line on
//                                 logging.getLogger("plucker") per stage (plucker/_progress.py)
//   on_stage(stage, model)        the model as each pipeline stage left it ("detected", "matched",
//                                 "triangulated", "refined": steps::StageSnapshot), a copy the callable
//                                 may keep; plucker.view.StageRecorder logs it on rerun's "stage" timeline
// The steps run with the GIL released; each call takes it back on the step's own thread (the steps call
// their hooks from the calling thread only). A stage's first and last update are forwarded, the others
// at most every 0.1 s. An exception raised by a callable (KeyboardInterrupt included) stops further calls
// and is raised when the step returns: the step itself runs to its end.

#include <memory>
#include <string>

#include "opaque_types.h"
#include "plucker/steps/stage_progress.h"

namespace plucker::python {

namespace nb = nanobind;

class StepHooks {
 public:
  // With the GIL. `step` names the calling function for the logger ("refine").
  StepHooks(const char* step, nb::object progress, nb::object on_stage);
  ~StepHooks();
  StepHooks(const StepHooks&) = delete;
  StepHooks& operator=(const StepHooks&) = delete;

  // For the step, called while the GIL is released.
  steps::StageProgress Progress();
  steps::StageSnapshot Snapshot();

  // With the GIL: on_stage(stage, copy of model) now (for a step that is one stage, after it ran).
  void Stage(const std::string& stage, const colmap::Reconstruction& model);
  // With the GIL, after the step: ends the logger's last stage line and logs `summary` (when not empty)
  // on plucker's logger; raises what a callable raised.
  void Finish(const std::string& summary = "");

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace plucker::python
