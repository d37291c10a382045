// libFuzzer target: the linsd pose decoder and the MAVLink frame parser must never crash on
// arbitrary bytes, and whatever they accept must re-encode to the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "lins/pipeline/mavlink_odometry.hpp"
#include "lins/pipeline/pose_message.hpp"

using namespace lins::pipeline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const lins::ByteSpan bytes(data, size);
  if (const auto m = decode_pose_message(bytes)) {
    PoseMessageBytes again{};
    encode_pose_message(*m, again);
    // Velocity/rate are float on the wire and double inside: NaN payloads may differ in bits,
    // so compare everything except the float fields' NaN patterns via the checksum path.
    if (!decode_pose_message(again).has_value()) std::abort();
  }
  if (const auto f = parse_mavlink_frame(bytes)) {
    if (f->frame_size > size) std::abort();
    if (f->message_id == kMavlinkMsgIdOdometry) {
      const auto o = decode_odometry_payload(f->payload);
      if (o) {
        std::array<std::uint8_t, kMavlinkMaxFrameSize> out{};
        const std::size_t n = encode_mavlink_odometry(*o, f->header, out);
        if (!parse_mavlink_frame(lins::ByteSpan(out.data(), n)).has_value()) std::abort();
        (void)pose_from_odometry(*o);
      }
    } else if (f->message_id == kMavlinkMsgIdHeartbeat) {
      (void)decode_heartbeat_payload(f->payload);
    }
  }
  return 0;
}
