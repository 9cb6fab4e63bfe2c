// Small scene files written by tests, so that sim tests do not depend on the shipped scenes' layout.
#pragma once

#include <fstream>
#include <string>

#include <unistd.h>

namespace switchopt::testing {

// A table (surface z = 0.75, centred at x = table_x) and the given extra MJCF bodies; returns the file path.
inline std::string WriteTestScene(const std::string& name, const std::string& extra_bodies, double table_x = 0.8) {
  const std::string path = "/tmp/switchopt_test_" + std::to_string(getpid()) + "_" + name + ".xml";
  std::ofstream out(path);
  out << "<mujoco model=\"" << name << "\"><worldbody>\n"
      << "<body name=\"table\" pos=\"" << table_x << " 0 0\"><geom name=\"table/top\" type=\"box\" size=\"0.4565 0.4565 0.02\" "
         "pos=\"0 0 0.73\"/></body>\n"
      << extra_bodies << "</worldbody></mujoco>\n";
  return path;
}

}  // namespace switchopt::testing
