// playmaker calibrate-camera --image FILE... [--config FILE] [--camera ID] [--field FILE]
//     [--point X,Y=PX,PY]... [--check X,Y=PX,PY]... [--height M] [--fixed-lens]
//     [--output FILE] [--debug-image OUT.png]
// The camera's lens (focal length, radial distortion k1, k2) and pose from the white field lines
// in its frames (vision/field_calibration.h), from the config's camera or from four or more field
// points clicked in the image (--point: metres in the field frame = pixels). Reports the lines'
// reprojection error, that of line points left out of the fit and of the --check points (the
// penalty mark, say), where the camera is; refuses a mirrored field frame; writes the camera's
// calibration section into the vision config (or --output) atomically, checked by reading it
// back, and a debug image with the field model over the first frame.

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "playmaker/core/config.h"
#include "playmaker/vision/field_calibration.h"
#include "playmaker/vision/media.h"
#include "playmaker/vision/vision_config.h"

namespace playmaker::app {
namespace {

struct CameraCalibrationOptions {
  std::vector<std::string> images;
  std::string config = vision::default_vision_config_path().string();
  std::string field;   // default: the 2002 field
  std::string output;  // default: the config itself
  std::string debug_image;
  std::vector<std::string> points, checks;
  int camera_id = -1;
  double height_m = 0.0;
  bool fixed_lens = false;
};

// "X,Y=PX,PY" (field metres = image pixels).
std::optional<vision::FieldPointObservation> parse_point(const std::string& text) {
  std::string t = text;
  for (char& c : t)
    if (c == ',' || c == '=') c = ' ';
  std::istringstream in(t);
  double x = 0, y = 0, px = 0, py = 0;
  if (!(in >> x >> y >> px >> py) || !(in >> std::ws).eof() || text.find('=') == std::string::npos)
    return std::nullopt;
  return vision::FieldPointObservation{{x, y, 0.0}, {px, py}};
}

// The camera's calibration as the vision config writes it (camera_model.cpp reads it back).
std::string calibration_yaml(const CameraCalibration& c, const std::string& pad) {
  const Vec3 r = c.pose.rodrigues(), t = c.pose.translation_m, p = c.pose.position_m();
  return fmt::format(
      "{0}id: {1}\n{0}image_size_px: [{2}, {3}]\n{0}fx_px: {4:.3f}\n{0}fy_px: {5:.3f}\n"
      "{0}cx_px: {6:.3f}\n{0}cy_px: {7:.3f}\n"
      "{0}distortion: [{8:.6f}, {9:.6f}, {10:.6f}, {11:.6f}, {12:.6f}]   # k1, k2, p1, p2, k3\n"
      "{0}pose:   # by calibrate-camera; the camera is at ({13:.4f}, {14:.4f}, {15:.4f}) m\n"
      "{0}  rvec: [{16:.8f}, {17:.8f}, {18:.8f}]\n{0}  tvec_m: [{19:.6f}, {20:.6f}, {21:.6f}]\n",
      pad, c.camera_id, c.image_width_px, c.image_height_px, c.intrinsics.fx_px, c.intrinsics.fy_px,
      c.intrinsics.cx_px, c.intrinsics.cy_px, c.distortion.k1, c.distortion.k2, c.distortion.p1,
      c.distortion.p2, c.distortion.k3, p.x(), p.y(), p.z(), r.x(), r.y(), r.z(), t.x(), t.y(),
      t.z());
}

int indent_of(const std::string& line) {
  const auto i = line.find_first_not_of(' ');
  return i == std::string::npos ? -1 : static_cast<int>(i);
}

// The config's text with camera `id`'s `calibration:` block replaced; nullopt when there is none.
std::optional<std::string> replace_calibration(const std::string& text,
                                               const CameraCalibration& c) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int ind = indent_of(lines[i]);
    if (ind < 0 || lines[i].compare(static_cast<std::size_t>(ind), 12, "calibration:") != 0)
      continue;
    std::size_t end = i + 1;
    bool ours = false;
    while (end < lines.size() && (indent_of(lines[end]) < 0 || indent_of(lines[end]) > ind)) {
      const std::string& l = lines[end];
      const auto at = l.find("id:");
      if (at != std::string::npos && static_cast<int>(at) == ind + 2 &&
          std::stoi(l.substr(at + 3)) == c.camera_id)
        ours = true;
      ++end;
    }
    if (!ours) continue;
    while (end > i + 1 && indent_of(lines[end - 1]) < 0) --end;  // keep the blank lines after
    std::string out;
    for (std::size_t k = 0; k <= i; ++k) out += lines[k] + "\n";
    out += calibration_yaml(c, std::string(static_cast<std::size_t>(ind + 2), ' '));
    for (std::size_t k = end; k < lines.size(); ++k) out += lines[k] + "\n";
    return out;
  }
  return std::nullopt;
}

// Camera `c`'s section into the config (or --output), through a temporary and a rename, and read
// back before the rename. False, having said why, when it could not be.
bool write_camera_section(const CameraCalibrationOptions& o, const CameraCalibration& c) {
  const std::filesystem::path out(o.output.empty() ? o.config : o.output);
  std::ifstream f(o.config);
  std::stringstream text;
  text << f.rdbuf();
  const auto updated = replace_calibration(text.str(), c);
  if (!updated) {
    fmt::print(stderr, "{}: error: no calibration block for camera {} to replace\n", o.config,
               c.camera_id);
    return false;
  }
  const std::filesystem::path tmp = out.string() + ".tmp";
  std::ofstream(tmp) << *updated;
  try {
    const vision::VisionConfig back = vision::load_vision_config(tmp);
    if (back.camera(c.camera_id) == nullptr) throw std::runtime_error("the camera is gone");
  } catch (const std::exception& e) {
    std::filesystem::remove(tmp);
    fmt::print(stderr, "{}: error: the updated config does not read back: {}\n", out.string(),
               e.what());
    return false;
  }
  std::filesystem::rename(tmp, out);
  fmt::print("wrote camera {} into {}\n", c.camera_id, out.string());
  return true;
}

int run_calibrate_camera(const CameraCalibrationOptions& o) {
  const vision::VisionConfig config = vision::load_vision_config(o.config);  // guarded()
  const int id = o.camera_id >= 0
                     ? o.camera_id
                     : (config.cameras.empty() ? 0 : config.cameras.front().calibration.camera_id);
  const vision::CameraConfig* camera = config.camera(id);
  if (camera == nullptr)
    return fmt::print(stderr, "{}: error: no camera with id {}\n", o.config, id), 1;
  FieldGeometry field;
  if (!o.field.empty()) {
    config::Node n = config::Node::load_file(o.field);
    read(n, field);
  }
  std::vector<vision::FieldPointObservation> points, checks;
  for (const auto& [list, out, flag] :
       {std::tuple{&o.points, &points, "--point"}, std::tuple{&o.checks, &checks, "--check"}}) {
    for (const std::string& s : *list) {
      const auto p = parse_point(s);
      if (!p)
        return fmt::print(stderr, "{} '{}': expected X,Y=PX,PY (field metres = pixels)\n", flag, s),
               2;
      out->push_back(*p);
    }
  }
  std::vector<cv::Mat> images;
  for (const std::string& path : o.images) {
    cv::Mat m = vision::media::read_image(path, cv::IMREAD_COLOR);
    if (m.empty()) return fmt::print(stderr, "{}: error: cannot read the image\n", path), 1;
    images.push_back(m);
  }
  try {
    CameraCalibration start = camera->calibration;
    if (!points.empty()) {
      start = vision::pose_from_points(start, points);
      fmt::print("from {} points: the camera at ({:+.3f}, {:+.3f}, {:.3f}) m, {:.2f} px\n",
                 points.size(), start.pose.position_m().x(), start.pose.position_m().y(),
                 start.pose.position_m().z(), vision::reprojection_rms_px(start, points));
    }
    vision::FieldCalibrationSettings settings;
    if (o.height_m > 0.0) settings.camera_height_m = o.height_m;
    settings.fit_distortion = !o.fixed_lens;
    const vision::FieldCalibrationResult r =
        vision::calibrate_from_field_lines(images, field, start, settings);
    const CameraCalibration& c = r.camera;
    const Vec3 p = c.pose.position_m();
    const Eigen::Vector3d axis = c.pose.rotation.transpose() * Eigen::Vector3d::UnitZ();
    fmt::print("lines: {} points, {:.3f} px rms across; {} held out: {:.3f} px\n", r.line_points,
               r.line_rms_px, r.held_out_points, r.held_out_rms_px);
    if (!checks.empty())
      fmt::print("check points: {} at {:.3f} px rms\n", checks.size(),
                 vision::reprojection_rms_px(c, checks));
    fmt::print(
        "camera {}: at ({:+.4f}, {:+.4f}, {:.4f}) m, looking along ({:+.3f}, {:+.3f}, {:+.3f}) "
        "({:.2f} deg from straight down); fx {:.1f} px, k1 {:+.4f}, k2 {:+.4f}\n",
        id, p.x(), p.y(), p.z(), axis.x(), axis.y(), axis.z(),
        std::acos(std::clamp(-axis.z(), -1.0, 1.0)) * 180.0 / kPi, c.intrinsics.fx_px,
        c.distortion.k1, c.distortion.k2);
    for (const std::string& n : r.notes) fmt::print("note: {}\n", n);
    if (!write_camera_section(o, c)) return 1;
    if (!o.debug_image.empty() &&
        !vision::media::write_image(o.debug_image,
                                    vision::draw_field_model(images.front(), c, field)))
      return fmt::print(stderr, "{}: error: cannot write the debug image\n", o.debug_image), 1;
  } catch (const vision::CalibrationError& e) {
    fmt::print(stderr, "playmaker calibrate-camera: error: {}\n", e.what());
    return 3;
  }
  return 0;
}

}  // namespace

void add_calibrate_camera_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand("calibrate-camera",
                                 "Fit a camera's lens and pose to the field lines in its images");
  auto o = std::make_shared<CameraCalibrationOptions>();
  cmd->add_option("--image", o->images, "frames of the camera (the same view)")->required();
  cmd->add_option("--config", o->config, "the vision configuration (its camera is the start)");
  cmd->add_option("--camera", o->camera_id, "which configured camera (default: the first)");
  cmd->add_option("--field", o->field, "the field geometry (default: the 2002 F180 field)");
  cmd->add_option("--point", o->points,
                  "X,Y=PX,PY: a field point (metres) and where it is in the image; four or more "
                  "give the first estimate");
  cmd->add_option("--check", o->checks,
                  "X,Y=PX,PY: a point not used in the fit, whose error is reported");
  cmd->add_option("--height", o->height_m,
                  "the camera's measured height (m): fixed, and the focal length fitted");
  cmd->add_flag("--fixed-lens", o->fixed_lens, "keep the config's distortion");
  cmd->add_option("--output", o->output, "where to write (default: the config itself)");
  cmd->add_option("--debug-image", o->debug_image, "the first frame with the field model (PNG)");
  cmd->callback([o, exit_code] {
    *exit_code = guarded("calibrate-camera", [&] { return run_calibrate_camera(*o); });
  });
}

}  // namespace playmaker::app
