// What the PLplot drawings of render/ share (plot_backend.cpp, field_map.cpp): the process-wide lock
// (PLplot keeps global state), a stream opened on a device and page with the house colours, and the
// publishing of a finished file. Only files that include PLplot's headers include this one.
#pragma once

#include <mutex>
#include <string>

class plstream;

namespace saw {

std::mutex& plplotMutex();
// PLplot ends the program when it cannot open its output file: path.tmp is created first, and IoError
// names the file and why it cannot be written. Returns path.tmp, the file to draw into.
std::string createPlotTempFile(const std::string& path);
// Device, page and colours: white background, black ink, the curve palette from cmap0 index 2.
void openPlotStream(plstream& pls, const std::string& device, const std::string& file, int pageW, int pageH);
// Moves the finished file tmp to path; throws IoError when it was cut short (a full disk) or cannot be
// renamed, std::runtime_error when PLplot wrote nothing.
void publishPlotFile(const std::string& tmp, const std::string& path, const std::string& device);

}  // namespace saw
