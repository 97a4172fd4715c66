#pragma once
// Which paths may receive a run's output files (result.h5, result.csv, result.xmf, ...). Checked where the
// scenario is read (so `icetank check` refuses what `run` would), for `--out` on the command line, and again
// where the folder is created. docs/scenario.md, <output><directory>, lists the rules.
#include <string>

namespace icetank {

// Why `dir` cannot serve as an output directory ("" when it can): it is empty; it resolves (symbolic links
// and "..", relative to the working directory) to the filesystem root or into /dev, /proc or /sys; or it
// exists and is not a directory.
std::string outputDirectoryProblem(const std::string& dir);

}  // namespace icetank
