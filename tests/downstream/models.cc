// A downstream tool that uses the installed plucker::simulation, plucker::model and plucker::vgg: simulates a scene,
// writes it as a COLMAP model, reads it back, triangulates its lines and checks them against the truth.
// Exit code 0 on success.
#include <cstdio>
#include <filesystem>
#include <string>

#include "plucker/colmap/io/reconstruction_io.h"
#include "plucker/metrics/line_metrics.h"
#include "plucker/model/model_line_triangulation.h"
#include "plucker/simulation/model_simulation.h"
#include "plucker/triangulation/line_triangulators.h"
#include "plucker/vgg/vgg_dataset.h"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  const fs::path dir = argc > 1 ? fs::path(argv[1]) : fs::temp_directory_path() / "plucker_downstream_models";
  fs::remove_all(dir);
  plucker::simulation::SimulationOptions options;
  options.noise_px = 0.0;
  plucker::colmap::Reconstruction input, reference;
  std::string error;
  if (!plucker::simulation::SimulateModels(options, &input, &reference, &error)) return std::puts(error.c_str()), 1;
  plucker::Status status = plucker::colmap::WriteModel(dir.string(), input, plucker::colmap::ModelFormat::kBinary);
  if (!status.ok()) return std::puts(status.message().c_str()), 1;
  plucker::colmap::Reconstruction model;
  status = plucker::colmap::ReadModel(dir.string(), &model);
  if (!status.ok()) return std::puts(status.message().c_str()), 1;
  const auto report = plucker::model::TriangulateModelLines(plucker::FindLineTriangulator("opta"), &model);
  double worst = 0.0;
  for (const auto& [id, line] : model.lines3D) {
    worst = std::max(worst, plucker::QuasiRiemannianLineDistance(line.line, reference.lines3D.at(id).line));
  }
  // The VGG reader names a missing directory rather than failing silently.
  const bool vgg_refused = !plucker::vgg::ReadVggDataset((dir / "no-such-set").string(), &error).has_value();
  std::printf("downstream_models: %d of %d lines, worst d_QR %.2e, VGG reader refused a missing set: %s\n",
              report.triangulated, report.tracks, worst, vgg_refused ? "yes" : "no");
  fs::remove_all(dir);
  return report.triangulated == report.tracks && report.tracks > 0 && worst < 1e-8 && vgg_refused ? 0 : 1;
}
