#include "progress_bar.hpp"

#include <unistd.h>

#include <cstdio>

namespace msim {

std::function<void(double)> progress_bar(bool enabled, std::string label) {
  auto bar = progress_bar_with_note(enabled, std::move(label));
  if (!bar) return {};
  return [bar](double fraction) { bar(fraction, {}); };
}

std::function<void(double, const std::string&)> progress_bar_with_note(bool enabled,
                                                                       std::string label) {
  if (!enabled || !isatty(fileno(stderr))) return {};
  return [label = std::move(label)](double fraction, const std::string& note) {
    const int width = 40;
    const int done = static_cast<int>(fraction * width);
    std::fprintf(stderr, "\r%s[%.*s%*s] %3d%%%s%s\033[K", label.c_str(), done,
                 "########################################", width - done, "",
                 static_cast<int>(fraction * 100.0 + 0.5), note.empty() ? "" : "  ", note.c_str());
    if (fraction >= 1.0) std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
  };
}

}  // namespace msim
