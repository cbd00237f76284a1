#include "bhadyn/model/bit_excitation.hpp"

namespace bhadyn::model {

BitExcitation bit_excitation(const BitSpec& bit) {
  BitExcitation e;
  e.multiple = bit.excitation_multiple();
  e.kind = bit.kind;
  e.label = std::to_string(e.multiple) + "x " +
            (bit.kind == BitKind::kRollerCone ? "roller-cone bit" : "PDC blades");
  return e;
}

BitExcitation bit_excitation(const Bha& bha) {
  for (const Component& c : bha.components) {
    if (c.type == ComponentType::kBit && c.bit) return bit_excitation(*c.bit);
  }
  return {};
}

}  // namespace bhadyn::model
