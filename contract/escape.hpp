#pragma once
// Escaping of text placed in XML (VTK files) and HTML (the reports): & < > " ' become entities,
// so a name or a message can never open a tag or end an attribute.
#include <string>
#include <string_view>

namespace contract {

std::string xml_escape(std::string_view text);

}  // namespace contract
