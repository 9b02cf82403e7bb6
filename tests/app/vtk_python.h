// The python3 that can import VTK (Debian python3-paraview or python3-vtk9), for the tests that read files back with VTK's
// own readers; empty when there is none (those tests skip, saying why).
#pragma once

#include <cstdlib>
#include <string>

namespace saw::test {

// The Debian interpreter first: python3-paraview (or python3-vtk9) installs VTK for it, not for other
// pythons on PATH.
inline std::string vtkPython() {
  for (const char* py : {"/usr/bin/python3", "python3"}) {
    const std::string cmd = std::string(py) + " -c 'import vtkmodules.vtkIOXML' > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return {};
}

}  // namespace saw::test
