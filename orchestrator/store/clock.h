// Wall-clock time stamps as stored: ISO 8601 UTC with milliseconds, which sort as text and which
// SQLite's date functions read (2026-12-13T09:41:07.123Z).
#pragma once

#include <chrono>
#include <string>

namespace twinmix::orchestrator {

std::string iso_time(std::chrono::system_clock::time_point t);
inline std::string iso_now() { return iso_time(std::chrono::system_clock::now()); }

}  // namespace twinmix::orchestrator
