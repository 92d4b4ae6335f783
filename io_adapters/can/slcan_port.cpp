#include "io_adapters/can/slcan_port.h"

namespace evtol::can {

SlcanPort::SlcanPort(std::unique_ptr<io::ByteLink> link, SlcanRole role, int bitrate)
    : link_(std::move(link)), role_(role) {
  const std::string rate = slcan_bitrate_command(bitrate);  // checked in either seat
  if (role_ == SlcanRole::kHost) {
    const std::string open = "C\r" + rate + "\rO\r";
    link_->write({reinterpret_cast<const std::uint8_t*>(open.data()), open.size()});
    bytes_sent_ += open.size();
  }
}

void SlcanPort::send(const std::vector<CanFrame>& frames) {
  std::string out;
  for (const CanFrame& f : frames) out += slcan_encode(f);
  if (out.empty()) return;
  const std::lock_guard<std::mutex> lock(write_mutex_);
  link_->write({reinterpret_cast<const std::uint8_t*>(out.data()), out.size()});
  bytes_sent_ += out.size();
}

std::vector<CanFrame> SlcanPort::receive(int timeout_ms) {
  std::uint8_t buf[4096];
  const std::size_t n = link_->read(buf, timeout_ms);
  bytes_received_ += n;
  std::vector<CanFrame> frames;
  std::string reply;
  for (SlcanItem& item : parser_.push({buf, n})) {
    if (auto* f = std::get_if<CanFrame>(&item)) {
      frames.push_back(*f);
      if (role_ == SlcanRole::kDevice) reply += f->extended ? "Z\r" : "z\r";
    } else if (auto* c = std::get_if<SlcanCommand>(&item); c && role_ == SlcanRole::kDevice) {
      if (c->text == "V") reply += "V1013\r";
      else if (c->text == "v") reply += "v0101\r";
      else if (c->text == "N") reply += "NE001\r";
      else if (c->text == "F") reply += "F00\r";
      else reply += "\r";
    }
  }
  if (!reply.empty()) {
    const std::lock_guard<std::mutex> lock(write_mutex_);
    link_->write({reinterpret_cast<const std::uint8_t*>(reply.data()), reply.size()});
    bytes_sent_ += reply.size();
  }
  return frames;
}

}  // namespace evtol::can
