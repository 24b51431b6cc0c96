// Recordings (engine/io/recording.hpp parse_recording): JSON Lines -> Recording. An accepted
// recording must hold frames of its layout, in time order, and write back to lines that read the
// same.
#include "engine/io/recording.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string source = "fuzz-recording.jsonl";
  const std::string text = tactus::fuzz::text_of(data, size);
  tactus::fuzz::expect_clean(source, [&] {
    const tactus::io::Recording rec = tactus::io::parse_recording(text, source);
    tactus::fuzz::check(rec.header.layout != nullptr, "no layout");
    const auto& layout = *rec.header.layout;
    for (std::size_t i = 0; i < rec.frames.size(); ++i) {
      const auto& f = rec.frames[i];
      tactus::fuzz::check(f.sensors.pressure.pressure_kpa.size() == layout.total_cells(), "frame size");
      if (i > 0) tactus::fuzz::check(f.sensors.t >= rec.frames[i - 1].sensors.t, "time order");
    }
    // Round trip of the frames behind the same header line (the first line that is not blank).
    std::size_t b = 0, e = 0;
    for (;;) {
      e = text.find('\n', b);
      if (e == std::string::npos) e = text.size();
      if (text.substr(b, e - b).find_first_not_of(" \t\r") != std::string::npos) break;
      b = e + 1;
    }
    std::string again = text.substr(b, e - b) + "\n";
    for (const auto& f : rec.frames) again += tactus::io::format_recording_frame(layout, f);
    const tactus::io::Recording back =
        tactus::fuzz::must_accept("reading the frames back", [&] { return tactus::io::parse_recording(again, source); });
    tactus::fuzz::check(back.frames.size() == rec.frames.size() && !back.truncated, "round trip frame count");
    for (std::size_t i = 0; i < rec.frames.size(); ++i) {
      tactus::fuzz::check(back.frames[i].sensors.t == rec.frames[i].sensors.t, "round trip time");
      tactus::fuzz::check(back.frames[i].sensors.pressure.pressure_kpa == rec.frames[i].sensors.pressure.pressure_kpa,
                          "round trip pressure");
    }
  });
  return 0;
}
