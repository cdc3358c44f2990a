#include "playmaker/vision/media.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

namespace playmaker::vision::media {
namespace {

struct Loaded {
  const Api* api = nullptr;
  std::string path;
  std::string error;  // when api is null
};

std::vector<std::filesystem::path> candidates() {
  std::vector<std::filesystem::path> out;
  // Named, it is the only place: a wrong name is an error, not a reason to take another.
  if (const char* env = std::getenv("PLAYMAKER_MEDIA_MODULE"); env != nullptr && *env != '\0') {
    out.emplace_back(env);
    return out;
  }
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back(exe.parent_path() / kModuleName);
    out.push_back(exe.parent_path().parent_path() / "lib" / "playmaker" / kModuleName);
  }
#ifdef PLAYMAKER_MEDIA_BUILD_PATH
  out.emplace_back(PLAYMAKER_MEDIA_BUILD_PATH);
#endif
  return out;
}

Loaded load() {
  Loaded out;
  std::string tried;
  for (const std::filesystem::path& p : candidates()) {
    std::error_code ec;
    if (!std::filesystem::exists(p, ec)) {
      tried += "\n  " + p.string() + ": not there";
      continue;
    }
    // Kept loaded for the life of the process (its objects may outlive any one user).
    void* handle = ::dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* why = ::dlerror();
      tried += "\n  " + p.string() + ": " + (why != nullptr ? why : "cannot be loaded");
      continue;
    }
    using Entry = const Api* (*)();
    auto* entry = reinterpret_cast<Entry>(::dlsym(handle, kApiSymbol));
    const Api* api = entry != nullptr ? entry() : nullptr;
    if (api == nullptr || api->version != kApiVersion) {
      tried += "\n  " + p.string() + ": not this build's media module (no " + kApiSymbol +
               " of version " + std::to_string(kApiVersion) + ")";
      continue;
    }
    out.api = api;
    out.path = p.string();
    return out;
  }
  out.error = std::string("image and video support is unavailable: cannot load ") + kModuleName +
              " (OpenCV's imgcodecs and videoio); looked at:" + tried;
  return out;
}

const Loaded& loaded() {
  static std::once_flag once;
  static Loaded state;
  std::call_once(once, [] { state = load(); });
  return state;
}

const Api& api() {
  const Loaded& l = loaded();
  if (l.api == nullptr) throw MediaUnavailable(l.error);
  return *l.api;
}

}  // namespace

cv::Mat read_image(const std::string& path, int flags) {
  return api().read_image(path, flags);
}

bool write_image(const std::string& path, const cv::Mat& image) {
  return api().write_image(path, image);
}

std::unique_ptr<VideoCapture> make_capture() {
  return api().make_capture();
}

std::unique_ptr<VideoWriter> open_writer(const std::string& path, int api_id, int code, double fps,
                                         cv::Size size) {
  return api().open_writer(path, api_id, code, fps, size);
}

std::string module_path() {
  (void)api();
  return loaded().path;
}

}  // namespace playmaker::vision::media
