// The two initial volumes whose mixing <M>(t) the paper follows (eq. 8, Figure 3): Volume One
// and Volume Two, named "one" and "two" in the store's curves table and the API, V1 and V2 in
// the trends' summaries. The schema's CHECK and its views name the words in SQL
// (orchestrator/store/schema.cpp), as a migration must keep them.
#pragma once

#include <string>

namespace twinmix::orchestrator {

enum class Volume { One, Two };
inline constexpr Volume kVolumes[] = {Volume::One, Volume::Two};

inline std::string word(Volume v) { return v == Volume::One ? "one" : "two"; }
inline std::string label(Volume v) { return v == Volume::One ? "V1" : "V2"; }

}  // namespace twinmix::orchestrator
