#pragma once
// Text helpers shared by the unit parser (model), the readers (io) and the writers above them.

#include <string_view>

namespace bhadyn::model {

// `s` without leading and trailing white space (std::isspace).
std::string_view trim(std::string_view s);

}  // namespace bhadyn::model
