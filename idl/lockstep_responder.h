#pragma once
// The controller's side of lockstep (idl/README.md, "Lockstep"), written once for every
// controller-side program (evtol_stub over DDS, evtol_stub_fc behind MAVLink or CAN).
//
// A lockstep sim republishes the sample it waits on until a command answers it, and a sim
// reset starts its samples again from a lower number. So, for each sample taken:
//   the key it last answered   -> the same answer again (no new control cycle)
//   a lower key                -> the sim was reset: the controller starts over, then
//                                 answers the sample as a new one
//   a higher key (or the first) -> one control cycle, and its answer is kept
// The key is what orders samples on the program's wire: the frame number over DDS, the
// sample time in microseconds over MAVLink and CAN.
//
// Not thread-safe, on purpose: take a sample and answer it under one lock. DDS delivers
// on one receive thread per transport (shared memory and UDP); a sample taken first but
// answered second would look like one from the past and restart the controller.
#include <cstdint>
#include <utility>

namespace evtol::lockstep {

template <class Answer>
class Responder {
 public:
  // The answer to send for the sample with this key. `restart(last_key)` is called for a
  // key below the last answered one, before `cycle()`; `cycle()` runs one control cycle and
  // returns its answer, which is kept for repeats. (A non-const reference: Fast DDS's
  // DataWriter::write takes a void*, and does not change the sample.)
  template <class Restart, class Cycle>
  Answer& respond(std::uint64_t key, Restart&& restart, Cycle&& cycle) {
    if (have_ && key == key_) return last_;
    if (have_ && key < key_) {
      const std::uint64_t last = key_;
      have_ = false;
      restart(last);
    }
    last_ = cycle();
    key_ = key;
    have_ = true;
    return last_;
  }

  // Drops the kept answer: the next sample is answered as the first (a controller that
  // starts over for its own reasons).
  void forget() { have_ = false; }

  bool has_answer() const { return have_; }
  std::uint64_t last_key() const { return key_; }

 private:
  Answer last_{};
  std::uint64_t key_ = 0;
  bool have_ = false;
};

}  // namespace evtol::lockstep
