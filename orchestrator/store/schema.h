// The store's schema as an ordered list of migrations. PRAGMA user_version holds the number of
// migrations applied; opening a store applies the missing ones, each in its own transaction.
// Never edit a migration that has shipped: append a new one.
#pragma once

#include <string>
#include <vector>

namespace twinmix::orchestrator {

struct Migration {
  int version;  // user_version after it is applied (1, 2, ...)
  std::string description;
  std::string sql;
};

const std::vector<Migration>& migrations();
int latest_schema_version();

}  // namespace twinmix::orchestrator
