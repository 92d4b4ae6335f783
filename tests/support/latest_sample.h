#pragma once
// A DDS reader listener for tests that keeps the newest valid sample of its topic.

#include <mutex>
#include <optional>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

namespace evtol::test {

template <class T>
class Latest : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    T s;
    eprosima::fastdds::dds::SampleInfo info;
    while (r->take_next_sample(&s, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(m_);
      last_ = s;
    }
  }
  std::optional<T> last() {
    std::lock_guard<std::mutex> lock(m_);
    return last_;
  }

 private:
  std::mutex m_;
  std::optional<T> last_;
};

}  // namespace evtol::test
