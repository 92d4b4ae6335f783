#pragma once
// Running the PNG scripts of tools/plots from evtol_analyze: the python3 that has
// matplotlib (the one on PATH first, else /usr/bin/python3, where Debian's
// python3-matplotlib installs; PATH may point at pyenv or a virtual environment), and
// quoting for the shell command line.

#include <string>

namespace evtol::app {

// Throws std::runtime_error saying what to install when neither has matplotlib.
std::string plot_python();
std::string shell_quote(const std::string& s);

}  // namespace evtol::app
