// Versions of osvp and of every library it uses, recorded in every output.
#pragma once

#include <nlohmann/json_fwd.hpp>

namespace osvp {

nlohmann::ordered_json versions_json();

}  // namespace osvp
