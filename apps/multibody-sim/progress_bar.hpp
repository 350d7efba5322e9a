#pragma once
// A progress bar for long runs, drawn on stderr only when it is a terminal.

#include <functional>
#include <string>

namespace msim {

// Empty (no drawing) when disabled or when stderr is piped; `label` is
// printed before the bar.
std::function<void(double)> progress_bar(bool enabled, std::string label = {});
// The same with a note after the percentage ("12/256 runs, 3 s left").
std::function<void(double, const std::string&)> progress_bar_with_note(bool enabled,
                                                                       std::string label = {});

}  // namespace msim
