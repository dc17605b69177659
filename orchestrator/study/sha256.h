// SHA-256 through OpenSSL's EVP interface, as lowercase hex.
#pragma once

#include <string>

namespace twinmix::orchestrator {

std::string sha256_hex(const std::string& data);

}  // namespace twinmix::orchestrator
