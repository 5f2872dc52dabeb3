// SerialPort over a bare pseudo-terminal: line splitting, timeouts, hang-up.

#include "bayes_imitation/urg/serial_port.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>

namespace bayes_imitation {
namespace urg {
namespace {

// A pty whose master end the test writes to and reads from.
class SerialPortTest : public ::testing::Test {
 protected:
  void SetUp() override {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    ASSERT_GE(master_, 0);
    ASSERT_EQ(::grantpt(master_), 0);
    ASSERT_EQ(::unlockpt(master_), 0);
    char name[128];
    ASSERT_EQ(::ptsname_r(master_, name, sizeof(name)), 0);
    std::string error;
    port_ = SerialPort::Open(name, 115200, &error);
    ASSERT_TRUE(port_) << error;
  }
  void TearDown() override {
    port_.reset();
    if (master_ >= 0) ::close(master_);
  }
  void Send(const std::string& bytes) {
    ASSERT_EQ(::write(master_, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  }
  ReadStatus Read(std::string* line, double timeout_s = 5.0) {
    std::string error;
    return port_->ReadLine(std::chrono::steady_clock::now() +
                               std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(timeout_s)),
                           line, &error);
  }

  int master_ = -1;
  std::unique_ptr<SerialPort> port_;
};

TEST_F(SerialPortTest, SplitsLfCrAndCrlfLines) {
  Send("VV\n00P\r\nDMIN:20;4\rlast\n\n");
  std::string line;
  for (const char* expected : {"VV", "00P", "DMIN:20;4", "last", ""}) {
    ASSERT_EQ(Read(&line), ReadStatus::kLine);
    EXPECT_EQ(line, expected);
  }
}

TEST_F(SerialPortTest, CrlfSplitAcrossReadsIsOneLineEnd) {
  std::string line;
  Send("QT\r");
  ASSERT_EQ(Read(&line), ReadStatus::kLine);
  EXPECT_EQ(line, "QT");
  Send("\n00P\n");
  ASSERT_EQ(Read(&line), ReadStatus::kLine);
  EXPECT_EQ(line, "00P");  // the LF of the CRLF did not make an empty line
}

TEST_F(SerialPortTest, PartialLineWaitsForItsEnd) {
  std::string line;
  Send("MD00");
  EXPECT_EQ(Read(&line, 0.2), ReadStatus::kTimeout);
  Send("44\n");
  ASSERT_EQ(Read(&line), ReadStatus::kLine);
  EXPECT_EQ(line, "MD0044");
}

TEST_F(SerialPortTest, EndlessGarbageComesBackInBoundedPieces) {
  // Written in pieces while the port reads, so the pty's own 4 KB buffer
  // never overflows (the kernel would drop bytes).
  std::thread writer([this] {
    for (int i = 0; i < 10; ++i) {
      Send(std::string(500, 'x'));
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    Send("\n");
  });
  std::string line;
  ASSERT_EQ(Read(&line), ReadStatus::kLine);
  EXPECT_EQ(line, std::string(4096, 'x'));
  ASSERT_EQ(Read(&line), ReadStatus::kLine);
  EXPECT_EQ(line, std::string(5000 - 4096, 'x'));
  writer.join();
}

TEST_F(SerialPortTest, WritesReachTheDevice) {
  std::string error;
  ASSERT_TRUE(port_->Write("QT\n", &error)) << error;
  char buffer[16] = {};
  ssize_t n = 0;
  for (int i = 0; i < 100 && n < 3; ++i) {
    const ssize_t got = ::read(master_, buffer + n, sizeof(buffer) - 1 - n);
    if (got > 0) n += got;
  }
  EXPECT_EQ(std::string(buffer, static_cast<size_t>(n)), "QT\n");
}

TEST_F(SerialPortTest, DiscardInputDropsPendingBytes) {
  // One write: when "stale" has been read, "half" sits in the port's buffer.
  Send("stale\nhalf");
  std::string line;
  ASSERT_EQ(Read(&line), ReadStatus::kLine);
  EXPECT_EQ(line, "stale");
  port_->DiscardInput();
  Send("fresh\n");
  ASSERT_EQ(Read(&line), ReadStatus::kLine);
  EXPECT_EQ(line, "fresh");
}

TEST_F(SerialPortTest, HangUpIsAnError) {
  ::close(master_);
  master_ = -1;
  std::string line;
  EXPECT_EQ(Read(&line), ReadStatus::kError);
}

TEST(SerialPortOpenTest, ErrorsNameThePath) {
  std::string error;
  EXPECT_FALSE(SerialPort::Open("/nonexistent/ttyACM9", 115200, &error));
  EXPECT_NE(error.find("/nonexistent/ttyACM9"), std::string::npos) << error;
  EXPECT_FALSE(SerialPort::Open("/dev/null", 115200, &error));  // not a tty
  EXPECT_NE(error.find("/dev/null: not a serial port"), std::string::npos) << error;
  EXPECT_FALSE(SerialPort::Open("/dev/null", 12345, &error));
  EXPECT_NE(error.find("unsupported baud rate 12345"), std::string::npos) << error;
}

}  // namespace
}  // namespace urg
}  // namespace bayes_imitation
