#include "io/files.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

namespace sb::io {

std::string TempPathFor(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string name =
      "." + p.stem().string() + ".tmp" + std::to_string(::getpid()) + p.extension().string();
  return (p.parent_path() / name).string();
}

void CommitTemp(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw ConfigError(path + ": cannot write (rename failed)");
  }
}

void WriteFileAtomic(const std::string& path, const std::string& contents) {
  const std::string tmp = TempPathFor(path);
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw ConfigError(path + ": cannot open for writing");
    out << contents;
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw ConfigError(path + ": write failed");
    }
  }
  CommitTemp(tmp, path);
}

void WriteImage(const std::string& path, const cv::Mat& img) {
  const std::string tmp = TempPathFor(path);
  bool ok = false;
  try {
    ok = cv::imwrite(tmp, img);
  } catch (const cv::Exception& e) {
    std::remove(tmp.c_str());
    throw ConfigError(path + ": cannot write image: " + e.what());
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw ConfigError(path + ": cannot write image (unknown extension or unwritable folder)");
  }
  CommitTemp(tmp, path);
}

}  // namespace sb::io
