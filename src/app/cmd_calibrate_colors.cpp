// playmaker calibrate-colors --image FILE... (--sample CLASS:X,Y[,R] | --region CLASS:X,Y,W,H)...
//     [--config FILE] [--output FILE] [--debug-image OUT.png] [--margin CLASS:LUMA,CHROMA]...
//     [--allow-overlap]
// Colour calibration for a new venue: the pixels under each sample (in every image given: frames
// of one camera) set that class's YUV box, widened by a margin for noise and light (per class with
// --margin); the other classes keep the thresholds of the config. Reports every pair of classes
// whose boxes overlap, how many sample pixels of each lie in the other's box and which class wins
// there (the first in the order orange, yellow, blue, pink, green). When a class's own samples
// would be seen as another class it is an error (exit 3) and nothing is written, unless
// --allow-overlap; otherwise it writes the colour file (atomically), its header saying which
// images, samples and margins it came from.

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgproc.hpp>

#include "commands.h"
#include "playmaker/vision/media.h"
#include "playmaker/vision/opencv_image.h"
#include "playmaker/vision/pipeline.h"
#include "playmaker/vision/vision_config.h"

namespace playmaker::app {

namespace {

struct CalibrateOptions {
  std::vector<std::string> images;
  std::vector<std::string> samples;  // CLASS:X,Y[,R]
  std::vector<std::string> regions;  // CLASS:X,Y,W,H
  std::string config = vision::default_vision_config_path().string();
  std::string output;  // default: colors.yaml beside the config
  std::string debug_image;
  int luma_margin = 25;
  int chroma_margin = 10;
  std::vector<std::string> margins;  // CLASS:LUMA,CHROMA
  bool allow_overlap = false;
};

using Margins = std::map<vision::ColorClass, std::array<int, 2>>;  // luma, chroma

struct Sample {
  vision::ColorClass color = vision::ColorClass::kNone;
  cv::Rect rect;
};

// CLASS:n,n,... into the class and the numbers.
bool parse_class_numbers(const std::string& text, vision::ColorClass* color, std::vector<int>* v,
                         std::string* error) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    *error = fmt::format("'{}': expected CLASS:numbers", text);
    return false;
  }
  const std::string name = text.substr(0, colon);
  *color = vision::ColorClass::kNone;
  for (std::size_t c = 1; c < vision::kColorClassNames.size(); ++c)
    if (vision::kColorClassNames[c] == name) *color = static_cast<vision::ColorClass>(c);
  if (*color == vision::ColorClass::kNone) {
    *error = fmt::format("'{}': unknown colour class '{}' (orange, yellow, blue, pink, green)",
                         text, name);
    return false;
  }
  std::string rest = text.substr(colon + 1);
  std::replace(rest.begin(), rest.end(), ',', ' ');
  std::istringstream in(rest);
  for (int x; in >> x;) v->push_back(x);
  if (!in.eof()) {
    *error = fmt::format("'{}': expected integers after the colon", text);
    return false;
  }
  return true;
}

std::optional<Sample> parse_sample(const std::string& text, bool region, std::string* error) {
  Sample s;
  std::vector<int> v;
  if (!parse_class_numbers(text, &s.color, &v, error)) return std::nullopt;
  if (region) {
    if (v.size() != 4 || v[2] <= 0 || v[3] <= 0) {
      *error = fmt::format("'{}': expected CLASS:X,Y,W,H", text);
      return std::nullopt;
    }
    s.rect = {v[0], v[1], v[2], v[3]};
  } else {
    if (v.size() != 2 && v.size() != 3) {
      *error = fmt::format("'{}': expected CLASS:X,Y or CLASS:X,Y,R", text);
      return std::nullopt;
    }
    const int r = v.size() == 3 ? std::max(0, v[2]) : 2;
    s.rect = {v[0] - r, v[1] - r, 2 * r + 1, 2 * r + 1};
  }
  return s;
}

// By value: nth_element reorders, and the caller's channels must stay in step (y[i], u[i], v[i] are
// one pixel). Reordering them in place scrambled the pixels that report_fit() classifies.
int percentile(std::vector<int> v, double p) {
  const auto k =
      static_cast<std::size_t>(std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// The YUV values of every sampled pixel, per class, over all images. Each channel is a list.
using SampledYuv = std::map<vision::ColorClass, std::array<std::vector<int>, 3>>;

SampledYuv sample_pixels(const std::vector<cv::Mat>& images, const std::vector<Sample>& samples) {
  SampledYuv yuv;
  for (const cv::Mat& m : images) {
    const cv::Rect bounds(0, 0, m.cols, m.rows);
    for (const Sample& s : samples) {
      const cv::Rect r = s.rect & bounds;
      if (r.empty()) {
        fmt::print(stderr, "warning: a {} sample lies outside the {}x{} image\n",
                   vision::to_string(s.color), m.cols, m.rows);
        continue;
      }
      for (int y = r.y; y < r.y + r.height; ++y)
        for (int x = r.x; x < r.x + r.width; ++x) {
          const auto* p = m.ptr<std::uint8_t>(y) + 3 * x;
          const vision::Yuv c = vision::bgr_to_yuv(p[0], p[1], p[2]);
          auto& v = yuv[s.color];
          v[0].push_back(c.y), v[1].push_back(c.u), v[2].push_back(c.v);
        }
    }
  }
  return yuv;
}

// Each sampled class's box: its samples' 1st to 99th percentile per channel, widened by the
// margins (robust to a few stray pixels in a sample). Classes without samples keep theirs.
vision::ColorConfig fit_classes(vision::ColorConfig colors, const SampledYuv& yuv, int luma_margin,
                                int chroma_margin, const Margins& per_class) {
  for (const auto& [color, channels] : yuv) {
    auto& t = colors.classes[static_cast<std::size_t>(color)];
    const auto own = per_class.find(color);
    const int luma = own != per_class.end() ? own->second[0] : luma_margin;
    const int chroma = own != per_class.end() ? own->second[1] : chroma_margin;
    const int margins[3] = {luma, chroma, chroma};
    std::array<int, 2>* ranges[3] = {&t.y, &t.u, &t.v};
    for (std::size_t k = 0; k < 3; ++k) {
      const int lo = percentile(channels[k], 0.01), hi = percentile(channels[k], 0.99);
      *ranges[k] = {std::clamp(lo - margins[k], 0, 255), std::clamp(hi + margins[k], 0, 255)};
    }
    t.enabled = true;
  }
  return colors;
}

// Prints how the new tables classify the samples; 3 when some class's samples fall in another
// class (which wins, being listed earlier), else 0.
int report_fit(const vision::ColorConfig& colors, const SampledYuv& yuv) {
  const vision::ColorTable table(colors);
  int status = 0;
  for (const auto& [color, channels] : yuv) {
    std::array<int, vision::kColorClassCount> got{};
    for (std::size_t i = 0; i < channels[0].size(); ++i)
      ++got[static_cast<std::size_t>(
          table.classify_yuv(channels[0][i], channels[1][i], channels[2][i]))];
    const auto& t = colors.classes[static_cast<std::size_t>(color)];
    const double n = static_cast<double>(channels[0].size());
    fmt::print("{:7} y [{:3}, {:3}] u [{:3}, {:3}] v [{:3}, {:3}]  {:5.1f} % of {} samples hit\n",
               vision::to_string(color), t.y[0], t.y[1], t.u[0], t.u[1], t.v[0], t.v[1],
               100.0 * got[static_cast<std::size_t>(color)] / n, channels[0].size());
    for (std::size_t c = 1; c < got.size(); ++c)
      if (c != static_cast<std::size_t>(color) && got[c] > 0) {
        fmt::print(
            "        error: {:.1f} % of its samples fall in {} (listed earlier, so it wins)\n",
            100.0 * got[c] / n, vision::kColorClassNames[c]);
        status = 3;
      }
  }
  return status;
}

// Every pair of enabled classes whose boxes overlap, with how many sample pixels of each lie in the
// other's box. Returns the number of the loser's samples that the winner takes (seen as it).
std::size_t report_overlaps(const vision::ColorConfig& colors, const SampledYuv& yuv) {
  const auto inside = [&](vision::ColorClass of, const vision::ColorThresholds& box) {
    const auto it = yuv.find(of);
    if (it == yuv.end()) return std::size_t{0};
    std::size_t n = 0;
    const auto& ch = it->second;
    for (std::size_t i = 0; i < ch[0].size(); ++i) n += box.contains(ch[0][i], ch[1][i], ch[2][i]);
    return n;
  };
  const auto samples = [&](vision::ColorClass of) {
    const auto it = yuv.find(of);
    return it == yuv.end() ? std::size_t{0} : it->second[0].size();
  };
  std::size_t taken = 0;
  const std::vector<vision::BoxOverlap> overlaps = vision::box_overlaps(colors);
  if (overlaps.empty()) fmt::print("no two classes' boxes overlap\n");
  for (const vision::BoxOverlap& o : overlaps) {
    const auto& w = colors.classes[static_cast<std::size_t>(o.winner)];
    const auto& l = colors.classes[static_cast<std::size_t>(o.loser)];
    const std::size_t lost = inside(o.loser, w);
    const std::size_t held = inside(o.winner, l);
    taken += lost;
    fmt::print(
        "{}: {} and {} overlap in y [{}, {}] u [{}, {}] v [{}, {}], where {} wins (listed first); "
        "{} of {}'s {} samples lie in {}'s box{}, {} of {}'s {} in {}'s\n",
        lost > 0 ? "error" : "warning", vision::to_string(o.winner), vision::to_string(o.loser),
        o.shared.y[0], o.shared.y[1], o.shared.u[0], o.shared.u[1], o.shared.v[0], o.shared.v[1],
        vision::to_string(o.winner), lost, vision::to_string(o.loser), samples(o.loser),
        vision::to_string(o.winner),
        lost > 0 ? " (seen as " + std::string(vision::to_string(o.winner)) + ")" : "", held,
        vision::to_string(o.winner), samples(o.winner), vision::to_string(o.loser));
  }
  return taken;
}

// Writes the colour file through a temporary and a rename, so that a reader (a running
// controller reloading it) sees the old file or the new one, never half of one. The header says
// where the thresholds came from.
bool write_colors(const std::filesystem::path& out, const vision::ColorConfig& colors,
                  const CalibrateOptions& o) {
  const std::filesystem::path tmp = out.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << "# Colour classes of the blob vision: boxes in YUV (BT.601 YCbCr, full range), 0..255.\n"
      << "# Written by `playmaker calibrate-colors` from " << o.samples.size() + o.regions.size()
      << " samples in " << o.images.size() << " image(s), starting from " << o.config << ".\n";
    for (const std::string& image : o.images) f << "#   image  " << image << "\n";
    for (const std::string& sample : o.samples) f << "#   sample " << sample << "\n";
    for (const std::string& region : o.regions) f << "#   region " << region << "\n";
    f << "#   margins: luma " << o.luma_margin << ", chroma " << o.chroma_margin;
    for (const std::string& m : o.margins) f << "; " << m;
    f << (o.allow_overlap ? "; overlaps allowed" : "") << "\n" << vision::to_yaml(colors);
    if (!f) return fmt::print(stderr, "{}: error: cannot write\n", tmp.string()), false;
  }
  std::filesystem::rename(tmp, out);
  fmt::print("wrote {}\n", out.string());
  return true;
}

// The first image through the vision with the new colours, the samples drawn on it.
bool write_debug_image(const std::string& path, const vision::VisionConfig& config,
                       const vision::ColorConfig& colors, const cv::Mat& image,
                       const std::vector<Sample>& samples) {
  vision::VisionPipeline pipeline(config);
  pipeline.set_colors(colors);
  const vision::ImageView view = vision::view_of(image);
  const int camera = config.cameras.empty() ? 0 : config.cameras.front().calibration.camera_id;
  const DetectionFrame f = pipeline.process(view, camera);
  cv::Mat debug = vision::draw_debug_image(view, pipeline.table(), pipeline.segmenter(), f);
  for (const Sample& s : samples) cv::rectangle(debug, s.rect, vision::display_color(s.color), 1);
  if (!vision::media::write_image(path, debug))
    return fmt::print(stderr, "{}: error: cannot write the debug image\n", path), false;
  return true;
}

int run_calibrate(const CalibrateOptions& o) {
  const vision::VisionConfig config = vision::load_vision_config(o.config);  // guarded()
  std::vector<Sample> samples;
  std::string error;
  for (const auto& s : o.samples) {
    auto p = parse_sample(s, false, &error);
    if (!p) return fmt::print(stderr, "--sample {}\n", error), 2;
    samples.push_back(*p);
  }
  for (const auto& s : o.regions) {
    auto p = parse_sample(s, true, &error);
    if (!p) return fmt::print(stderr, "--region {}\n", error), 2;
    samples.push_back(*p);
  }
  Margins margins;
  for (const auto& m : o.margins) {
    vision::ColorClass color = vision::ColorClass::kNone;
    std::vector<int> v;
    if (!parse_class_numbers(m, &color, &v, &error))
      return fmt::print(stderr, "--margin {}\n", error), 2;
    if (v.size() != 2 || v[0] < 0 || v[1] < 0 || v[0] > 255 || v[1] > 255)
      return fmt::print(stderr, "--margin '{}': expected CLASS:LUMA,CHROMA (levels 0..255)\n", m),
             2;
    margins[color] = {v[0], v[1]};
  }
  std::vector<cv::Mat> images;
  for (const auto& path : o.images) {
    cv::Mat m = vision::media::read_image(path, cv::IMREAD_COLOR);
    if (m.empty()) return fmt::print(stderr, "{}: error: cannot read the image\n", path), 1;
    images.push_back(m);
  }
  const SampledYuv yuv = sample_pixels(images, samples);
  const vision::ColorConfig colors =
      fit_classes(config.colors, yuv, o.luma_margin, o.chroma_margin, margins);
  const int status = report_fit(colors, yuv);
  const std::size_t taken = report_overlaps(colors, yuv);
  const std::filesystem::path out =
      o.output.empty() ? std::filesystem::path(o.config).parent_path() / "colors.yaml"
                       : std::filesystem::path(o.output);
  if ((status != 0 || taken > 0) && !o.allow_overlap) {
    fmt::print(stderr,
               "{}: not written: some samples would be seen as another class (above); narrow "
               "the margins (--margin CLASS:LUMA,CHROMA) or the samples, or pass "
               "--allow-overlap\n",
               out.string());
    return 3;
  }
  if (!write_colors(out, colors, o)) return 1;
  if (!o.debug_image.empty() && !images.empty() &&
      !write_debug_image(o.debug_image, config, colors, images.front(), samples))
    return 1;
  return 0;
}

}  // namespace

void add_calibrate_colors_command(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "calibrate-colors", "Set the vision's colour thresholds from sample points or regions");
  auto o = std::make_shared<CalibrateOptions>();
  cmd->add_option("--image", o->images, "frames of the camera (the samples are read in each)")
      ->required();
  cmd->add_option("--sample", o->samples, "CLASS:X,Y[,R]: pixels within R (2) of (X, Y)");
  cmd->add_option("--region", o->regions, "CLASS:X,Y,W,H: a rectangle of pixels");
  cmd->add_option("--config", o->config, "the vision configuration to start from");
  cmd->add_option("--output", o->output,
                  "the colour file to write (default: colors.yaml beside the config)");
  cmd->add_option("--debug-image", o->debug_image,
                  "the first image segmented with the new thresholds (PNG)");
  cmd->add_option("--luma-margin", o->luma_margin, "levels added around the samples' Y range");
  cmd->add_option("--chroma-margin", o->chroma_margin,
                  "levels added around the samples' U and V ranges");
  cmd->add_option("--margin", o->margins,
                  "CLASS:LUMA,CHROMA: that class's margins instead (e.g. orange:3,8)");
  cmd->add_flag("--allow-overlap", o->allow_overlap,
                "write the file even when some samples would be seen as another class");
  cmd->callback([o, exit_code] {
    if (o->samples.empty() && o->regions.empty()) {
      fmt::print(stderr, "playmaker calibrate-colors: give at least one --sample or --region\n");
      *exit_code = 2;
      return;
    }
    *exit_code = guarded("calibrate-colors", [&] { return run_calibrate(*o); });
  });
}

}  // namespace playmaker::app
