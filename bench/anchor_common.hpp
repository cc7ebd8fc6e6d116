// What the C++ anchor programs share: reading a binary point file, their peak memory, the set
// name of a path, and the median of their timings.
#pragma once

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

inline std::vector<double> read_points(const char *path) {
  std::ifstream f(path, std::ios::binary);
  uint64_t n = 0;
  f.read(reinterpret_cast<char *>(&n), 8);
  std::vector<double> xy(2 * n);
  f.read(reinterpret_cast<char *>(xy.data()), static_cast<std::streamsize>(16 * n));
  return xy;
}

inline double peak_mib() {
  std::ifstream s("/proc/self/status");
  std::string line;
  while (std::getline(s, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return -1;
}

inline std::string set_name(std::string path) {
  path = path.substr(path.find_last_of('/') + 1);
  return path.substr(0, path.rfind('.'));
}

inline double median(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
