#pragma once
// A PNG plot by gnuplot, committed whole: the commands write `png`.tmp (their terminal and
// `set output` given here), renamed into place when gnuplot succeeds; the script and the
// plot's data files are removed either way.
#include <filesystem>
#include <string>
#include <vector>

namespace bumpwave::driver {

// `commands`: everything after the terminal and the output. Throws CommandFailed.
void plot_png(const std::filesystem::path& png, const std::string& commands,
              const std::vector<std::filesystem::path>& data_files);

}  // namespace bumpwave::driver
