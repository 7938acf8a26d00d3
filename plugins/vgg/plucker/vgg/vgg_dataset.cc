#include "plucker/vgg/vgg_dataset.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace plucker::vgg {

namespace {

namespace fs = std::filesystem;

// Calls parse(fields, where) for every line of a whitespace-separated text file, where = "path:line";
// parse returns false with `error` set to stop. False with a message if the file cannot be opened.
template <typename Parse>
bool ForEachFieldRow(const std::string& path, std::string* error, Parse&& parse) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot open " + path;
    return false;
  }
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream stream(line);
    std::vector<std::string> fields;
    std::string field;
    while (stream >> field) fields.push_back(field);
    if (!fields.empty() && !parse(fields, path + ":" + std::to_string(line_number))) return false;
  }
  return true;
}

// Rows of at least `min_columns` finite numbers (extra columns ignored).
bool ReadNumberRows(const std::string& path, size_t min_columns, std::vector<std::vector<double>>* rows,
                    std::string* error) {
  return ForEachFieldRow(path, error, [&](const std::vector<std::string>& fields, const std::string& where) {
    std::vector<double> row;
    for (const std::string& field : fields) {
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      if (*end != '\0' || !std::isfinite(value)) {
        *error = where + ": not a finite number: '" + field + "'";
        return false;
      }
      row.push_back(value);
    }
    if (row.size() < min_columns) {
      *error = where + ": expected at least " + std::to_string(min_columns) + " numbers, got " +
               std::to_string(row.size());
      return false;
    }
    rows->push_back(row);
    return true;
  });
}

// n-view match file: '*' or -1 for "not seen"; one column per view.
bool ReadTracks(const std::string& path, size_t num_views, std::vector<std::vector<int>>* tracks,
                std::string* error) {
  return ForEachFieldRow(path, error, [&](const std::vector<std::string>& fields, const std::string& where) {
    std::vector<int> track;
    for (const std::string& field : fields) {
      if (field == "*") {
        track.push_back(-1);
        continue;
      }
      char* end = nullptr;
      const long id = std::strtol(field.c_str(), &end, 10);
      if (*end != '\0' || id < -1 || id > 10000000) {
        *error = where + ": bad feature id '" + field + "'";
        return false;
      }
      track.push_back(static_cast<int>(id));
    }
    if (track.size() != num_views) {
      *error = where + ": expected " + std::to_string(num_views) + " columns (one per view), got " +
               std::to_string(track.size());
      return false;
    }
    tracks->push_back(track);
    return true;
  });
}

bool ReadPgmSize(const std::string& path, double* width, double* height) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  if (!(in >> magic) || (magic != "P5" && magic != "P2")) return false;
  int values[2];
  for (int& v : values) {
    in >> std::ws;
    while (in.peek() == '#') {
      std::string comment;
      std::getline(in, comment);
      in >> std::ws;
    }
    if (!(in >> v)) return false;
  }
  *width = values[0];
  *height = values[1];
  return true;
}

// Where a set's files are. Two layouts are published:
//  standard (Model House, Corridor): 3D/<prefix>.000.P, 2D/<prefix>.000.lines, 2D/<prefix>.nview-lines,
//    3D/<prefix>.l3d, views from 000;
//  variant (Merton College I–III, University Library, Wadham College): 2D/001.P, 2D/001.lines,
//    2D/nview-lines, 3D/l3d, no prefix, views from 001.
struct Layout {
  std::string dir2d, dir3d, camera_dir, images_dir;
  std::string file_prefix;  // "house." or ""
  int first_view = 0;

  std::string ViewFile(const std::string& dir, int view, const char* extension) const {
    char name[32];
    std::snprintf(name, sizeof(name), "%03d.", view + first_view);
    return dir + "/" + file_prefix + name + extension;
  }
  std::string SetFile(const std::string& dir, const char* name) const { return dir + "/" + file_prefix + name; }
};

bool FindLayout(const std::string& directory, Layout* layout, std::string* prefix, std::string* error) {
  layout->dir2d = directory + "/2D";
  layout->dir3d = directory + "/3D";
  layout->images_dir = directory + "/images";
  std::error_code ec;
  bool found = false;
  for (const auto& entry : fs::directory_iterator(layout->dir2d, ec)) {
    const std::string name = entry.path().filename().string();
    const std::string suffix = "nview-lines";
    if (name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      layout->file_prefix = name.substr(0, name.size() - suffix.size());
      found = true;
    }
  }
  if (ec || !found) {
    *error = "no nview-lines file in " + layout->dir2d + (ec ? ": " + ec.message() : "");
    return false;
  }
  *prefix = layout->file_prefix.empty() ? fs::path(directory).lexically_normal().filename().string()
                                        : layout->file_prefix.substr(0, layout->file_prefix.size() - 1);
  for (const std::string& dir : {layout->dir3d, layout->dir2d}) {
    for (int first : {0, 1}) {
      layout->camera_dir = dir;
      layout->first_view = first;
      if (fs::exists(layout->ViewFile(dir, 0, "P"), ec)) return true;
    }
  }
  *error = "no camera files " + layout->file_prefix + "000.P or 001.P in " + layout->dir3d + " or " + layout->dir2d;
  return false;
}

}  // namespace

std::optional<VggDataset> ReadVggDataset(const std::string& directory, std::string* error) {
  VggDataset data;
  Layout layout;
  if (!FindLayout(directory, &layout, &data.prefix, error)) return std::nullopt;
  const std::string& dir2d = layout.dir2d;
  const std::string& dir3d = layout.dir3d;
  for (int v = 0; fs::exists(layout.ViewFile(layout.camera_dir, v, "P")); ++v) {
    VggView view;
    std::vector<std::vector<double>> rows;
    const std::string p_file = layout.ViewFile(layout.camera_dir, v, "P");
    if (!ReadNumberRows(p_file, 4, &rows, error)) return std::nullopt;
    if (rows.size() != 3) {
      *error = p_file + ": expected 3 rows of 4 numbers, got " + std::to_string(rows.size()) + " rows";
      return std::nullopt;
    }
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) view.P(r, c) = rows[r][c];
    }
    rows.clear();
    if (!ReadNumberRows(layout.ViewFile(dir2d, v, "lines"), 4, &rows, error)) return std::nullopt;
    for (const auto& row : rows) view.segments.emplace_back(row[0], row[1], row[2], row[3]);
    rows.clear();
    const std::string corners = layout.ViewFile(dir2d, v, "corners");
    if (fs::exists(corners)) {
      if (!ReadNumberRows(corners, 2, &rows, error)) return std::nullopt;
      for (const auto& row : rows) view.corners.emplace_back(row[0], row[1]);
    }
    // The image: <prefix>###.pgm (its header gives the size), else .jpg / .png by name only.
    const std::string stem = fs::path(layout.ViewFile(layout.images_dir, v, "pgm")).stem().string();
    view.image_name = stem + ".pgm";
    for (const char* extension : {".jpg", ".png"}) {
      if (!fs::exists(layout.images_dir + "/" + view.image_name) && fs::exists(layout.images_dir + "/" + stem + extension)) {
        view.image_name = stem + extension;
      }
    }
    if (!ReadPgmSize(layout.images_dir + "/" + view.image_name, &view.width, &view.height)) {
      // No PGM: the extent of the features, which is what the normalisation needs.
      double w = 1.0, h = 1.0;
      for (const auto& s : view.segments) w = std::max({w, s(0), s(2)}), h = std::max({h, s(1), s(3)});
      for (const auto& c : view.corners) w = std::max(w, c(0)), h = std::max(h, c(1));
      view.width = std::ceil(w);
      view.height = std::ceil(h);
    }
    data.views.push_back(view);
  }
  const std::string nview_lines = layout.SetFile(dir2d, "nview-lines");
  if (!ReadTracks(nview_lines, data.views.size(), &data.line_tracks, error)) return std::nullopt;
  const std::string nview_corners = layout.SetFile(dir2d, "nview-corners");
  if (fs::exists(nview_corners) && !ReadTracks(nview_corners, data.views.size(), &data.point_tracks, error)) {
    return std::nullopt;
  }
  for (size_t r = 0; r < data.line_tracks.size(); ++r) {
    for (size_t v = 0; v < data.views.size(); ++v) {
      const int id = data.line_tracks[r][v];
      if (id >= static_cast<int>(data.views[v].segments.size())) {
        *error = nview_lines + ":" + std::to_string(r + 1) + ": segment " +
                 std::to_string(id) + " of view " + std::to_string(v) + " does not exist";
        return std::nullopt;
      }
    }
  }
  std::vector<std::vector<double>> rows;
  const std::string l3d = layout.SetFile(dir3d, "l3d");
  if (fs::exists(l3d)) {
    if (!ReadNumberRows(l3d, 6, &rows, error)) return std::nullopt;
    for (const auto& row : rows) {
      Eigen::Matrix<double, 6, 1> seg;
      for (int i = 0; i < 6; ++i) seg(i) = row[i];
      data.reference_lines.push_back(seg);
    }
  }
  rows.clear();
  const std::string p3d = layout.SetFile(dir3d, "p3d");
  if (fs::exists(p3d)) {
    if (!ReadNumberRows(p3d, 3, &rows, error)) return std::nullopt;
    for (const auto& row : rows) data.reference_points.emplace_back(row[0], row[1], row[2]);
  }
  return data;
}

}  // namespace plucker::vgg
