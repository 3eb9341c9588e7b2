#include "sim_side/overlay/text_width.hpp"

namespace helio {
namespace {

// DejaVu Sans horizontal advances (hmtx) of U+0020 .. U+007E in font units of a 2048 em.
constexpr unsigned short kAdvance[95] = {
    651,  821,  942,  1716, 1303, 1946, 1597, 563,  799,  799,  1024, 1716, 651,  739,  651,  690,
    1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 690,  690,  1716, 1716, 1716, 1087,
    2048, 1401, 1405, 1430, 1577, 1294, 1178, 1587, 1540, 604,  604,  1343, 1141, 1767, 1532, 1612,
    1235, 1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403, 1251, 1403, 799,  690,  799,  1716, 1024,
    1024, 1255, 1300, 1126, 1300, 1260, 721,  1300, 1298, 569,  569,  1186, 569,  1995, 1298, 1253,
    1300, 1300, 842,  1067, 803,  1298, 1212, 1675, 1212, 1212, 1075, 1303, 690,  1303, 1716};
constexpr double kEm = 2048.0;

}  // namespace

double text_width_em(std::string_view utf8) {
  double units = 0;
  for (const char ch : utf8) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7F) {
      units += kAdvance[c - 0x20];
    } else if ((c & 0xC0) != 0x80) {  // the first byte of a non-ASCII character (or a control)
      units += kEm;
    }
  }
  return units / kEm;
}

}  // namespace helio
