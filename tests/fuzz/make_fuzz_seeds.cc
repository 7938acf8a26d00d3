// The fuzzers' seed corpus (tests/fuzz/corpus/<harness>/), made by plucker itself: the files plucker
// writes for the base model (fuzz_support.h) and a few variants, the VGG test set's files.
//   make_fuzz_seeds DIR           writes the corpus into DIR
//   make_fuzz_seeds --check DIR   fails (exit 1, naming the file) unless DIR holds exactly that corpus
// CTest runs the check on the committed corpus (fuzz_seeds_are_what_plucker_writes).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "fuzz_support.h"
#include "plucker/colmap/io/image_maps.h"
#include "plucker/colmap/io/line_descriptors_io.h"
#include "plucker/colmap/io/line_io_text.h"
#include "plucker/colmap/io/line_matches_text.h"
#include "plucker/colmap/io/reconstruction_io_binary.h"
#include "plucker/colmap/io/reconstruction_io_text.h"
#include "plucker/colmap/io/segment_samples_text.h"
#include "plucker/formats/line_map_obj.h"
#include "plucker/formats/line_map_ply.h"
#include "plucker/formats/surface_obj.h"
#include "plucker/formats/surface_ply.h"
#include "plucker/sim/simulated_scene.h"
#include "support/vgg_test_set.h"
#if PLUCKER_FUZZ_SEEDS_WITH_STEPS
#include "map_lines_task_seeds.h"
#endif

namespace {

namespace fs = std::filesystem;
using namespace plucker;

using Corpus = std::map<std::string, std::string>;  // relative path → contents

// One camera of each of COLMAP's 11 models, with realistic parameters.
colmap::Reconstruction EveryCameraModel() {
  const std::vector<std::vector<double>> params = {
      {500, 320, 240},
      {510, 490, 321, 239},
      {500, 320, 240, 0.05},
      {500, 320, 240, 0.05, -0.01},
      {510, 490, 321, 239, 0.05, -0.01, 0.001, -0.0005},
      {300, 301, 320, 240, 0.02, -0.005, 0.001, -0.0002},
      {510, 490, 321, 239, 0.05, -0.01, 0.001, -0.0005, 0.002, 0.01, -0.002, 0.0005},
      {400, 401, 320, 240, 0.8},
      {300, 320, 240, 0.02},
      {300, 320, 240, 0.02, -0.003},
      {300, 301, 320, 240, 0.02, -0.005, 0.001, -0.0005, 0.0005, -0.0001, 0.001, -0.0007}};
  colmap::Reconstruction model;
  for (int id = 0; id < 11; ++id) {
    colmap::Camera camera;
    camera.camera_id = static_cast<colmap::camera_t>(id + 1);
    camera.model_id = id;
    camera.width = 640;
    camera.height = 480;
    camera.params = params[id];
    model.cameras[camera.camera_id] = camera;
  }
  return model;
}

Corpus MakeCorpus() {
  Corpus corpus;
  const colmap::Reconstruction base = fuzz::BaseModel();
  colmap::Reconstruction untriangulated = base;  // line tracks to triangulate: no lines3D rows
  untriangulated.lines3D.clear();
  corpus["cameras_text/base"] = colmap::CamerasText(base);
  corpus["cameras_text/every_model"] = colmap::CamerasText(EveryCameraModel());
  corpus["cameras_binary/base"] = colmap::CamerasBinary(base);
  corpus["cameras_binary/every_model"] = colmap::CamerasBinary(EveryCameraModel());
  corpus["images_text/base"] = colmap::ImagesText(base);
  corpus["images_binary/base"] = colmap::ImagesBinary(base);
  corpus["points3d_text/base"] = colmap::Points3DText(base);
  corpus["points3d_binary/base"] = colmap::Points3DBinary(base);
  corpus["lines2d_text/base"] = colmap::Lines2DText(base);
  colmap::Reconstruction sampled = base;  // two edge samples per segment, at a third and two thirds
  for (auto& [key, segment] : sampled.segments2D) {
    segment.samples = {segment.p1 + (segment.p2 - segment.p1) / 3.0,
                       segment.p1 + (segment.p2 - segment.p1) * (2.0 / 3.0)};
  }
  corpus["lines2d_samples/base"] = colmap::SegmentSamplesText(sampled);
  corpus["lines3d_text/base"] = colmap::Lines3DText(base);
  corpus["lines3d_text/none"] = colmap::Lines3DText(untriangulated);
  colmap::ImageMaps maps;
  for (const auto& [id, image] : base.images) {
    maps[id].model_from_original << 1.0, -0.0125 * id, 0.0, 0.0, 1.0, 0.0;
  }
  corpus["image_maps/base"] = colmap::ImageMapsText(maps);
  // Descriptors of every segment (bytes from the segment's ids), and matches between the segments of
  // each track, as match-lines writes them.
  colmap::LineDescriptors descriptors;
  for (const auto& [key, segment] : base.segments2D) {
    colmap::LineDescriptor& d = descriptors[key.first][key.second];
    for (size_t i = 0; i < d.size(); ++i) d[i] = static_cast<uint8_t>(key.first * 31 + key.second * 7 + i);
  }
  std::string descriptor_bytes;
  if (!colmap::LineDescriptorsBinary(base, descriptors, &descriptor_bytes).ok()) std::exit(1);
  corpus["line_descriptors/base"] = descriptor_bytes;
  colmap::LineMatches matches;
  for (const auto& [key1, segment1] : base.segments2D) {
    for (const auto& [key2, segment2] : base.segments2D) {
      if (key1.first >= key2.first || segment1.line3D_id != segment2.line3D_id) continue;
      colmap::LineMatch match;
      match.image_id1 = key1.first;
      match.segment_id1 = key1.second;
      match.image_id2 = key2.first;
      match.segment_id2 = key2.second;
      match.score = 0.75 + 0.125 * static_cast<double>(matches.size() % 3);
      match.support_views = static_cast<int>(matches.size() % 2);
      match.overlap = 0.9;
      match.plane_angle_deg = 12.5;
      match.descriptor_distance = matches.size() % 2 == 0 ? -1 : 40;
      match.line3D_id = segment1.line3D_id;
      matches.push_back(match);
    }
  }
  corpus["line_matches/base"] = colmap::LineMatchesText(matches);
  // The line map formats of import-lines (line_map_fuzzer.cc: the first byte picks the format): OBJ and
  // PLY as plucker exports them; LIMAP's tracks, Line3D++'s text and VGG's .l3d in their documented
  // layouts (pipeline/io/*.h, vgg/vgg_l3d.h), from the base model's lines.
  const formats::LineMapFile lines = formats::LineMapOf(base, false);
  auto number = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.17g", v);
    return std::string(buffer);
  };
  auto xyz = [&](const Eigen::Vector3d& p) { return number(p.x()) + " " + number(p.y()) + " " + number(p.z()); };
  std::string limap = std::to_string(lines.segments.size()) + "\n", line3dpp, l3d;
  for (const formats::LineMapSegment& segment : lines.segments) {
    const colmap::Line3D& line = base.lines3D.at(segment.id);
    std::string images, ids, supports;
    for (const colmap::LineTrackElement& e : line.track) {
      images += std::to_string(e.image_id) + " ";
      ids += std::to_string(e.segment_id) + " ";
      const colmap::LineSegment2D& s2 = base.segments2D.at({e.image_id, e.segment_id});
      supports += " " + std::to_string(e.image_id) + " " + std::to_string(e.segment_id) + " " + number(s2.p1.x()) +
                  " " + number(s2.p1.y()) + " " + number(s2.p2.x()) + " " + number(s2.p2.y());
    }
    limap += std::to_string(segment.id) + " " + std::to_string(line.track.size()) + " " +
             std::to_string(line.track.size()) + "\n" + xyz(segment.p1) + "\n" + xyz(segment.p2) + "\n" + images +
             "\n" + ids + "\n";
    line3dpp +=
        "1 " + xyz(segment.p1) + " " + xyz(segment.p2) + " " + std::to_string(line.track.size()) + supports + "\n";
    l3d += xyz(segment.p1) + " " + xyz(segment.p2) + "\n";
  }
  std::string ply;
  if (!formats::LineMapPly(lines, &ply).ok()) std::exit(1);
  corpus["line_map/limap"] = std::string(1, '\0') + limap;
  corpus["line_map/line3dpp"] = std::string(1, '\1') + line3dpp;
  corpus["line_map/obj"] = std::string(1, '\2') + formats::LineMapObj(lines);
  corpus["line_map/ply"] = std::string(1, '\3') + ply;
  corpus["line_map/l3d"] = std::string(1, '\4') + l3d;
  // Point clouds and meshes (surface_fuzzer.cc: the first byte picks PLY or OBJ): the simulated walls as
  // plucker writes them, their corners alone as a cloud, and a binary little-endian PLY by hand (float
  // coordinates, a quad face, an extra element), as scanners and MeshLab write.
  formats::SurfaceFile walls;
  for (const SimulatedTriangle& t : SimulatedSceneSurface("planes")) {
    const int first = static_cast<int>(walls.vertices.size());
    walls.vertices.insert(walls.vertices.end(), {t.a, t.b, t.c});
    walls.triangles.emplace_back(first, first + 1, first + 2);
  }
  formats::SurfaceFile corners;
  corners.vertices = walls.vertices;
  corpus["surface/ply_mesh"] = std::string(1, '\0') + formats::SurfacePly(walls);
  corpus["surface/ply_cloud"] = std::string(1, '\0') + formats::SurfacePly(corners);
  corpus["surface/obj_mesh"] = std::string(1, '\1') + formats::SurfaceObj(walls);
  std::string binary =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nelement edge 1\n"
      "property int vertex1\nproperty int vertex2\nend_header\n";
  auto f32 = [&](float v) { binary.append(reinterpret_cast<const char*>(&v), 4); };
  auto i32 = [&](int32_t v) { binary.append(reinterpret_cast<const char*>(&v), 4); };
  const float quad[4][3] = {{0, 0, 0}, {0, 2, 0}, {0, 2, 2}, {0, 0, 2}};
  for (const auto& v : quad) f32(v[0]), f32(v[1]), f32(v[2]);
  binary += '\4';
  i32(0), i32(1), i32(2), i32(3);
  i32(0), i32(2);
  corpus["surface/ply_binary"] = std::string(1, '\0') + binary;
  // Image headers (image_header.h): the smallest files of each parsed format that the parser reads as
  // whole images, written by hand (the parser checks structure, not pixel data or checksums).
  auto big_endian32 = [](uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                       static_cast<char>(v)};
  };
  corpus["image_header/png"] = std::string("\x89PNG\r\n\x1A\n", 8) + big_endian32(13) + "IHDR" + big_endian32(4) +
                               big_endian32(3) + std::string("\x08\x00\x00\x00\x00", 5) + big_endian32(0) +
                               big_endian32(0) + "IEND" + big_endian32(0);
  corpus["image_header/jpeg"] = std::string("\xFF\xD8\xFF\xC0\x00\x0B\x08\x00\x03\x00\x04\x01\x01\x11\x00", 15) +
                                std::string("\xFF\xDA\x00\x08\x01\x01\x00\x00\x3F\x00\x12\x34\xFF\xD9", 14);
  corpus["image_header/pgm"] = "P5\n4 3\n255\n" + std::string(12, '\x80');
  corpus["image_header/pbm_ascii"] = "P1\n# a comment\n2 2\n0 1\n1 0\n";
  std::string bmp = "BM" + std::string(12, '\0') + std::string("\x28\x00\x00\x00\x04\x00\x00\x00\xFD\xFF\xFF\xFF", 12);
  corpus["image_header/bmp"] = bmp + std::string(28, '\0');
  // The VGG set: one seed per file, its index (in sorted order, as the harness picks it) first.
  const std::string vgg_dir = fuzz::ScratchDirectory() + "/seed_vgg";
  fs::remove_all(vgg_dir);
  std::string error;
  if (!vgg::WriteVggDataset(vgg_dir, vgg::testing::MakeSyntheticVggSet(), &error)) {
    std::cerr << "make_fuzz_seeds: " << error << "\n";
    std::exit(1);
  }
  fs::create_directories(vgg_dir + "/images");
  std::ofstream(vgg_dir + "/images/toy.000.pgm") << "P5\n320 240\n255\n";
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& entry : fs::recursive_directory_iterator(vgg_dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    files.emplace_back(entry.path().lexically_relative(vgg_dir).string(),
                       std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  }
  std::sort(files.begin(), files.end());
  for (size_t i = 0; i < files.size(); ++i) {
    std::string name = files[i].first;
    std::replace(name.begin(), name.end(), '/', '_');
    corpus["vgg_dataset/" + name] = std::string(1, static_cast<char>(i)) + files[i].second;
  }
  fs::remove_all(vgg_dir);
#if PLUCKER_FUZZ_SEEDS_WITH_STEPS
  // The map-lines task harness (its first byte 3 or 4: a valid header, then these bytes).
  const fuzz::TaskSample sample = fuzz::BaseMatchingTask();
  corpus["map_lines_task/matching_task"] = '\3' + sample.task.substr(fuzz::HeaderBytes(sample.task));
  corpus["map_lines_task/matching_result"] = '\4' + sample.result.substr(fuzz::HeaderBytes(sample.result));
#endif
  return corpus;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  const bool check = argc == 3 && std::string(argv[1]) == "--check";
  if (!(argc == 2 || check)) {
    std::cerr << "usage: make_fuzz_seeds DIR | make_fuzz_seeds --check DIR\n";
    return 2;
  }
  const fs::path dir = argv[argc - 1];
  const Corpus corpus = MakeCorpus();
  if (!check) {
    for (const auto& [name, contents] : corpus) {
      fs::create_directories((dir / name).parent_path());
      std::ofstream(dir / name, std::ios::binary | std::ios::trunc) << contents;
    }
    return 0;
  }
  int problems = 0;
  for (const auto& [name, contents] : corpus) {
    if (!fs::exists(dir / name) || Read(dir / name) != contents) {
      std::cerr << "make_fuzz_seeds: " << (dir / name).string() << " is not what plucker writes now; regenerate the "
                << "corpus: build/bin/make_fuzz_seeds tests/fuzz/corpus\n";
      ++problems;
    }
  }
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = entry.path().lexically_relative(dir).string();
#if !PLUCKER_FUZZ_SEEDS_WITH_STEPS
    if (name.rfind("map_lines_task/", 0) == 0) continue;  // a build without OpenCV cannot write these
#endif
    if (entry.is_regular_file() && corpus.count(name) == 0) {
      std::cerr << "make_fuzz_seeds: " << entry.path().string() << " is not part of the corpus plucker writes\n";
      ++problems;
    }
  }
  return problems == 0 ? 0 : 1;
}
