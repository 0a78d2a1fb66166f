#pragma once
// A scanner for what the SDK's public headers must not show (issue 8, part 2): allocator
// types, a SIMD kernel switch or a read of the environment, Points3D::resize_for_overwrite,
// and classes whose private data is anything but one pimpl pointer. Comments and string
// literals are ignored except where a rule says otherwise (a kernel switch's environment
// variable documented in a comment is still a switch a lab would come to rely on).
#include <string>
#include <vector>

namespace kinelab::test::host {

/// Every finding in header text `text`, each "NAME:LINE: what", NAME being `name`.
std::vector<std::string> header_surface_findings(const std::string& name, const std::string& text);

/// `text` with comments and string/character literals blanked out (newlines kept, so line
/// numbers stay).
std::string strip_comments_and_literals(const std::string& text);

}  // namespace kinelab::test::host
