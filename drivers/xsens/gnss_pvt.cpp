#include "drivers/xsens/gnss_pvt.hpp"

namespace lins::xsens {

GnssPvt decode_gnss_pvt(ByteSpan d) noexcept {
  GnssPvt g;
  g.itow_ms = load_be<std::uint32_t>(d, 0);
  g.year = load_be<std::uint16_t>(d, 4);
  g.month = d[6];
  g.day = d[7];
  g.hour = d[8];
  g.minute = d[9];
  g.second = d[10];
  g.valid = d[11];
  g.t_acc_ns = load_be<std::uint32_t>(d, 12);
  g.nano = load_be<std::int32_t>(d, 16);
  g.fix_type = d[20];
  g.flags = d[21];
  g.num_sv = d[22];
  g.reserved1 = d[23];
  g.lon_1e7deg = load_be<std::int32_t>(d, 24);
  g.lat_1e7deg = load_be<std::int32_t>(d, 28);
  g.height_mm = load_be<std::int32_t>(d, 32);
  g.hmsl_mm = load_be<std::int32_t>(d, 36);
  g.h_acc_mm = load_be<std::uint32_t>(d, 40);
  g.v_acc_mm = load_be<std::uint32_t>(d, 44);
  g.vel_n_mm_s = load_be<std::int32_t>(d, 48);
  g.vel_e_mm_s = load_be<std::int32_t>(d, 52);
  g.vel_d_mm_s = load_be<std::int32_t>(d, 56);
  g.ground_speed_mm_s = load_be<std::int32_t>(d, 60);
  g.head_mot_1e5deg = load_be<std::int32_t>(d, 64);
  g.s_acc_mm_s = load_be<std::uint32_t>(d, 68);
  g.head_acc_1e5deg = load_be<std::uint32_t>(d, 72);
  g.head_veh_1e5deg = load_be<std::int32_t>(d, 76);
  g.gdop = load_be<std::uint16_t>(d, 80);
  g.pdop = load_be<std::uint16_t>(d, 82);
  g.tdop = load_be<std::uint16_t>(d, 84);
  g.vdop = load_be<std::uint16_t>(d, 86);
  g.hdop = load_be<std::uint16_t>(d, 88);
  g.ndop = load_be<std::uint16_t>(d, 90);
  g.edop = load_be<std::uint16_t>(d, 92);
  return g;
}

}  // namespace lins::xsens
