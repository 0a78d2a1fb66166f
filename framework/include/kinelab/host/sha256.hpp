#pragma once
/// \file
/// SHA-256 for the host: the implementation is shared with the SDK's kinelab-manifest tool
/// (sdk/tools/common), which writes the library hashes the host checks.

#include "kinelab_tools/sha256.hpp"

namespace kinelab::host {

using tools::Sha256;
using tools::sha256_file;
using tools::sha256_hex;

}  // namespace kinelab::host
