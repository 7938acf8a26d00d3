#include "plucker/vgg/vgg_dataset.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace plucker::vgg {

namespace {

namespace fs = std::filesystem;

// Calls parse(fields, where, line) for every non-empty line of a whitespace-separated text file, where =
// "path:line"; parse returns false with `error` set to stop. False with a message if the file cannot be opened.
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
    if (!fields.empty() && !parse(fields, path + ":" + std::to_string(line_number), line_number)) return false;
  }
  return true;
}

// Rows of at least `min_columns` finite numbers no larger than `max_magnitude` (extra columns ignored).
bool ReadNumberRows(const std::string& path, size_t min_columns, double max_magnitude,
                    std::vector<std::vector<double>>* rows, std::string* error) {
  return ForEachFieldRow(path, error, [&](const std::vector<std::string>& fields, const std::string& where, int) {
    std::vector<double> row;
    for (const std::string& field : fields) {
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      if (*end != '\0' || !std::isfinite(value)) {
        *error = where + ": not a finite number: '" + field + "'";
        return false;
      }
      if (!(std::abs(value) <= max_magnitude)) {
        char limit[32];
        std::snprintf(limit, sizeof(limit), "%g", max_magnitude);
        *error = where + ": '" + field + "' is out of range (magnitude at most " + limit + ")";
        return false;
      }
      row.push_back(value);
    }
    if (row.size() < min_columns) {
      *error =
          where + ": expected at least " + std::to_string(min_columns) + " numbers, got " + std::to_string(row.size());
      return false;
    }
    rows->push_back(row);
    return true;
  });
}

// n-view match file: '*' or -1 for "not seen"; one column per view. `lines` receives each row's line
// number in the file.
bool ReadTracks(const std::string& path, size_t num_views, std::vector<std::vector<int>>* tracks,
                std::vector<int>* lines, std::string* error) {
  return ForEachFieldRow(path, error,
                         [&](const std::vector<std::string>& fields, const std::string& where, int line_number) {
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
                             *error = where + ": expected " + std::to_string(num_views) +
                                      " columns (one per view), got " + std::to_string(track.size());
                             return false;
                           }
                           tracks->push_back(track);
                           lines->push_back(line_number);
                           return true;
                         });
}

// The size in a PGM header. kAbsent when the file does not exist or is not a PGM (the size then comes
// from the features); kBad, with `error` naming the file, for a PGM whose size cannot be read or is not
// a positive number of pixels.
enum class PgmSize { kAbsent, kOk, kBad };

PgmSize ReadPgmSize(const std::string& path, double* width, double* height, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  if (!in || !(in >> magic) || (magic != "P5" && magic != "P2")) return PgmSize::kAbsent;
  long long values[2];
  for (long long& v : values) {
    in >> std::ws;
    while (in.peek() == '#') {
      std::string comment;
      std::getline(in, comment);
      in >> std::ws;
    }
    if (!(in >> v)) {
      *error = path + ": PGM header: cannot read the image size";
      return PgmSize::kBad;
    }
  }
  if (values[0] < 1 || values[1] < 1 || values[0] > kMaxVggImageSide || values[1] > kMaxVggImageSide) {
    *error = path + ": PGM header: image size " + std::to_string(values[0]) + " x " + std::to_string(values[1]) +
             " is not a positive number of pixels (at most " + std::to_string(kMaxVggImageSide) + " a side)";
    return PgmSize::kBad;
  }
  *width = static_cast<double>(values[0]);
  *height = static_cast<double>(values[1]);
  return PgmSize::kOk;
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
    view.camera_file = p_file;
    if (!ReadNumberRows(p_file, 4, kMaxVggMagnitude, &rows, error)) return std::nullopt;
    if (rows.size() != 3) {
      *error = p_file + ": expected 3 rows of 4 numbers, got " + std::to_string(rows.size()) + " rows";
      return std::nullopt;
    }
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) view.P(r, c) = rows[r][c];
    }
    // A finite camera has a non-singular left 3×3 block (relative to its size: P has any scale).
    const double m_norm = view.P.leftCols<3>().norm();
    if (!(std::abs(view.P.leftCols<3>().determinant()) > 1e-12 * m_norm * m_norm * m_norm)) {
      *error = p_file + ": the left 3x3 block of the camera matrix is singular: not a finite camera";
      return std::nullopt;
    }
    rows.clear();
    if (!ReadNumberRows(layout.ViewFile(dir2d, v, "lines"), 4, kMaxVggPixel, &rows, error)) return std::nullopt;
    for (const auto& row : rows) view.segments.emplace_back(row[0], row[1], row[2], row[3]);
    rows.clear();
    const std::string corners = layout.ViewFile(dir2d, v, "corners");
    if (fs::exists(corners)) {
      if (!ReadNumberRows(corners, 2, kMaxVggPixel, &rows, error)) return std::nullopt;
      for (const auto& row : rows) view.corners.emplace_back(row[0], row[1]);
    }
    // The image: <prefix>###.pgm (its header gives the size), else .jpg / .png by name only.
    const std::string stem = fs::path(layout.ViewFile(layout.images_dir, v, "pgm")).stem().string();
    view.image_name = stem + ".pgm";
    for (const char* extension : {".jpg", ".png"}) {
      if (!fs::exists(layout.images_dir + "/" + view.image_name) &&
          fs::exists(layout.images_dir + "/" + stem + extension)) {
        view.image_name = stem + extension;
      }
    }
    const PgmSize pgm = ReadPgmSize(layout.images_dir + "/" + view.image_name, &view.width, &view.height, error);
    if (pgm == PgmSize::kBad) return std::nullopt;
    if (pgm == PgmSize::kAbsent) {
      // No PGM: the extent of the features, which is what the normalisation needs.
      double w = 1.0, h = 1.0;
      for (const auto& s : view.segments) w = std::max({w, s(0), s(2)}), h = std::max({h, s(1), s(3)});
      for (const auto& c : view.corners) w = std::max(w, c(0)), h = std::max(h, c(1));
      view.width = std::ceil(w);
      view.height = std::ceil(h);
    }
    data.views.push_back(view);
  }
  if (data.views.empty()) {
    *error = "no camera files in " + layout.camera_dir;
    return std::nullopt;
  }
  const std::string nview_lines = layout.SetFile(dir2d, "nview-lines");
  data.line_tracks_file = nview_lines;
  std::vector<int> line_rows;
  if (!ReadTracks(nview_lines, data.views.size(), &data.line_tracks, &line_rows, error)) return std::nullopt;
  const std::string nview_corners = layout.SetFile(dir2d, "nview-corners");
  std::vector<int> corner_rows;
  if (fs::exists(nview_corners)) {
    data.point_tracks_file = nview_corners;
    if (!ReadTracks(nview_corners, data.views.size(), &data.point_tracks, &corner_rows, error)) return std::nullopt;
  }
  // Every id must name a feature of its view; the message gives the file's line number.
  auto check_ids = [&](const std::vector<std::vector<int>>& tracks, const std::vector<int>& lines,
                       const std::string& file, const char* what, auto&& count) {
    for (size_t r = 0; r < tracks.size(); ++r) {
      for (size_t v = 0; v < data.views.size(); ++v) {
        const int id = tracks[r][v];
        if (id >= static_cast<int>(count(data.views[v]))) {
          *error = file + ":" + std::to_string(lines[r]) + ": " + what + " " + std::to_string(id) + " of view " +
                   std::to_string(v) + " (" + data.views[v].camera_file + ") does not exist (the view has " +
                   std::to_string(count(data.views[v])) + ")";
          return false;
        }
      }
    }
    return true;
  };
  if (!check_ids(data.line_tracks, line_rows, nview_lines, "segment",
                 [](const VggView& v) { return v.segments.size(); }) ||
      !check_ids(data.point_tracks, corner_rows, nview_corners, "corner",
                 [](const VggView& v) { return v.corners.size(); })) {
    return std::nullopt;
  }
  std::vector<std::vector<double>> rows;
  const std::string l3d = layout.SetFile(dir3d, "l3d");
  if (fs::exists(l3d)) {
    if (!ReadNumberRows(l3d, 6, kMaxVggMagnitude, &rows, error)) return std::nullopt;
    for (size_t r = 0; r < rows.size(); ++r) {
      Eigen::Matrix<double, 6, 1> seg;
      for (int i = 0; i < 6; ++i) seg(i) = rows[r][i];
      if (seg.head<3>() == seg.tail<3>()) {
        *error = l3d + ": row " + std::to_string(r + 1) + ": the segment's two endpoints coincide (no line)";
        return std::nullopt;
      }
      data.reference_lines.push_back(seg);
    }
  }
  rows.clear();
  const std::string p3d = layout.SetFile(dir3d, "p3d");
  if (fs::exists(p3d)) {
    if (!ReadNumberRows(p3d, 3, kMaxVggMagnitude, &rows, error)) return std::nullopt;
    for (const auto& row : rows) data.reference_points.emplace_back(row[0], row[1], row[2]);
  }
  return data;
}

bool WriteVggDataset(const std::string& directory, const VggDataset& data, std::string* error) {
  const std::string prefix = (data.prefix.empty() ? "set" : data.prefix) + ".";
  std::error_code ec;
  fs::create_directories(directory + "/2D", ec);
  if (!ec) fs::create_directories(directory + "/3D", ec);
  if (ec) {
    *error = directory + ": cannot create 2D/ and 3D/: " + ec.message();
    return false;
  }
  bool ok = true;
  auto write = [&](const std::string& path, const std::string& contents) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << contents;
    out.close();
    if (!out && ok) {
      *error = path + ": write failed";
      ok = false;
    }
  };
  auto number = [](double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.17g", value);
    return std::string(buffer);
  };
  auto tracks_text = [](const std::vector<std::vector<int>>& tracks) {
    std::string out;
    for (const std::vector<int>& track : tracks) {
      for (size_t v = 0; v < track.size(); ++v)
        out += (v ? " " : "") + (track[v] < 0 ? std::string("*") : std::to_string(track[v]));
      out += "\n";
    }
    return out;
  };
  for (size_t v = 0; v < data.views.size(); ++v) {
    char index[32];
    std::snprintf(index, sizeof(index), "%03zu.", v);
    const VggView& view = data.views[v];
    std::string camera, lines, corners;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) camera += (c ? " " : "") + number(view.P(r, c));
      camera += "\n";
    }
    for (const Eigen::Vector4d& s : view.segments) {
      lines += number(s(0)) + " " + number(s(1)) + " " + number(s(2)) + " " + number(s(3)) + "\n";
    }
    for (const Eigen::Vector2d& c : view.corners) corners += number(c(0)) + " " + number(c(1)) + "\n";
    write(directory + "/3D/" + prefix + index + "P", camera);
    write(directory + "/2D/" + prefix + index + "lines", lines);
    write(directory + "/2D/" + prefix + index + "corners", corners);
  }
  write(directory + "/2D/" + prefix + "nview-lines", tracks_text(data.line_tracks));
  if (!data.point_tracks.empty()) write(directory + "/2D/" + prefix + "nview-corners", tracks_text(data.point_tracks));
  if (!data.reference_lines.empty()) {
    std::string l3d;
    for (const auto& s : data.reference_lines) {
      for (int i = 0; i < 6; ++i) l3d += (i ? " " : "") + number(s(i));
      l3d += "\n";
    }
    write(directory + "/3D/" + prefix + "l3d", l3d);
  }
  if (!data.reference_points.empty()) {
    std::string p3d;
    for (const Eigen::Vector3d& p : data.reference_points)
      p3d += number(p(0)) + " " + number(p(1)) + " " + number(p(2)) + "\n";
    write(directory + "/3D/" + prefix + "p3d", p3d);
  }
  return ok;
}

}  // namespace plucker::vgg
