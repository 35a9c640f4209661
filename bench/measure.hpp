#pragma once

// What the benchmarks measure time and CPU with: clocks, this process's threads, percentiles.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include <cstdlib>
#include <dirent.h>
#include <time.h>
#include <unistd.h>

namespace flockxr::bench {

inline double steady_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

inline double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

inline std::set<long> thread_ids() {
  std::set<long> out;
  if (DIR* d = opendir("/proc/self/task")) {
    while (const dirent* e = readdir(d))
      if (e->d_name[0] != '.') out.insert(std::atol(e->d_name));
    closedir(d);
  }
  return out;
}

/// utime + stime [s] of the process or thread whose /proc stat file is `stat_path`
/// (/proc/<pid>/stat, /proc/self/task/<tid>/stat; clock ticks); NAN when unknown.
inline double proc_stat_cpu_s(const std::string& stat_path) {
  std::ifstream in(stat_path);
  std::string line;
  if (!std::getline(in, line)) return NAN;
  const auto close = line.rfind(')');
  if (close == std::string::npos) return NAN;
  std::istringstream fields(line.substr(close + 2));
  std::string f;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; fields >> f; ++i) {  // field 3 is the state; 14 utime, 15 stime
    if (i == 14) utime = std::stoull(f);
    if (i == 15) {
      stime = std::stoull(f);
      break;
    }
  }
  return static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

/// voluntary_ctxt_switches of thread `tid` of this process (how often it went to sleep); -1 when unknown.
inline long task_sleeps(long tid) {
  std::ifstream in("/proc/self/task/" + std::to_string(tid) + "/status");
  std::string line;
  while (tid > 0 && std::getline(in, line))
    if (line.rfind("voluntary_ctxt_switches:", 0) == 0) return std::atol(line.c_str() + 24);
  return -1;
}

inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))];
}

}  // namespace flockxr::bench
