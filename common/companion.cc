#include "common/companion.h"

#include <unistd.h>

#include <climits>

namespace sb {

std::string BesideExecutable(const std::string& name) {
  char self[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return "";
  const std::string exe(self, static_cast<std::size_t>(n));
  return exe.substr(0, exe.rfind('/') + 1) + name;
}

}  // namespace sb
