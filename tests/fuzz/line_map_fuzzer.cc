// libFuzzer harness: the other tools' line map files that `import-lines` reads. The first byte picks the
// format — LIMAP's alltracks.txt, Line3D++'s text output, OBJ, PLY, VGG's .l3d — the rest is the file.
// What a reader accepts must become a valid model (LineMapModel) whose segments are finite with two
// distinct endpoints, and must survive plucker's OBJ export and import with the same endpoints.
#include "fuzz_support.h"
#include "plucker/colmap/scene/model_checks.h"
#include "plucker/formats/limap_tracks.h"
#include "plucker/formats/line3dpp_lines.h"
#include "plucker/formats/line_map_obj.h"
#include "plucker/formats/line_map_ply.h"
#include "plucker/formats/vgg_l3d.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace plucker;
  if (size == 0) return 0;
  formats::LineMapFile map;
  Status status = Status::Ok();
  switch (data[0] % 5) {
    case 0: status = formats::ReadLimapTracks(fuzz::WriteFile("alltracks.txt", data + 1, size - 1), &map); break;
    case 1: status = formats::ReadLine3DppText(fuzz::WriteFile("Line3D++.txt", data + 1, size - 1), &map); break;
    case 2: status = formats::ReadLineMapObj(fuzz::WriteFile("map.obj", data + 1, size - 1), &map); break;
    case 3: status = formats::ReadLineMapPly(fuzz::WriteFile("map.ply", data + 1, size - 1), &map); break;
    default: status = formats::ReadVggL3d(fuzz::WriteFile("map.l3d", data + 1, size - 1), &map); break;
  }
  if (!status.ok()) return 0;
  for (const formats::LineMapSegment& segment : map.segments) {
    fuzz::Require(segment.p1.allFinite() && segment.p2.allFinite(), "read segments are finite");
    fuzz::Require(segment.p1 != segment.p2, "read segments have a direction");
  }
  colmap::Reconstruction model;
  if (!formats::LineMapModel(map, "map", &model).ok()) return 0;  // e.g. a repeated id
  fuzz::Require(colmap::ValidateReconstruction(model).ok(), "the model of a line map is valid");
  formats::LineMapFile again;
  fuzz::Require(formats::ReadLineMapObj(
                    fuzz::WriteFile("again.obj", formats::LineMapObj(formats::LineMapOf(model, false))), &again)
                    .ok(),
                "the exported OBJ reads again");
  fuzz::Require(again.segments.size() == model.lines3D.size(), "every line comes back from the OBJ");
  size_t i = 0;
  for (const auto& [id, line] : model.lines3D) {
    fuzz::Require(again.segments[i].p1 == line.p1 && again.segments[i].p2 == line.p2, "OBJ endpoints round trip");
    ++i;
  }
  return 0;
}
