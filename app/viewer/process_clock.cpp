#include "app/viewer/process_clock.hpp"

#include <cstdio>
#include <cstring>
#include <ctime>

#include <unistd.h>

namespace skinlab::viewer {

double seconds_since_process_start() {
  std::FILE* f = std::fopen("/proc/self/stat", "r");
  if (!f) return -1.0;
  char buffer[1024] = {};
  const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, f);
  std::fclose(f);
  const char* p = std::strrchr(buffer, ')');  // the command's name may hold spaces and parentheses
  if (!p || n == 0) return -1.0;
  // The name is field 2; the start time is field 22, each field after one space.
  for (int field = 2; field < 22 && p; ++field) p = std::strchr(p + 1, ' ');
  unsigned long long start_ticks = 0;
  if (!p || std::sscanf(p + 1, "%llu", &start_ticks) != 1) return -1.0;
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec) -
         static_cast<double>(start_ticks) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

}  // namespace skinlab::viewer
