#pragma once
// The bit's axial and torsional excitation: k events per revolution of the bit, the blade count
// of a PDC bit or the cone count of a roller-cone bit (BitSpec::excitation_multiple). The one
// lookup of the bit in a BHA for every analysis (critical speeds, NATFREQ, modal, forced).

#include <string>

#include "bhadyn/model/bha.hpp"

namespace bhadyn::model {

struct BitExcitation {
  int multiple = 0;  // k; 0 when the BHA has no bit
  BitKind kind = BitKind::kPdc;
  std::string label = "bit";  // "6x PDC blades", "3x roller-cone bit"; "bit" without a bit
};

BitExcitation bit_excitation(const BitSpec& bit);
// The first bit component of the BHA (components are listed bit first).
BitExcitation bit_excitation(const Bha& bha);

}  // namespace bhadyn::model
