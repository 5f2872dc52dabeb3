// The emulators' shared control side (serial/emulator_control): the fault
// command words and what is pending of them. Expected values from the
// commands' documented defaults (docs/urg.md, urg_emulator --help).
#include "bayes_imitation/serial/emulator_control.h"

#include <string>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace serial {
namespace {

TEST(FaultCommandTest, WordsAmountsAndDefaults) {
  std::string message;
  auto c = ParseFaultCommand("garbage", &message);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->fault, LinkFault::kGarbage);
  EXPECT_FALSE(c->amount_given);
  EXPECT_EQ(c->amount, 1.0);
  c = ParseFaultCommand("silence", &message);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->fault, LinkFault::kSilence);
  EXPECT_EQ(c->amount, 2.0);  // seconds by default
  c = ParseFaultCommand("  disconnect 0.5", &message);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->fault, LinkFault::kDisconnect);
  EXPECT_TRUE(c->amount_given);
  EXPECT_EQ(c->amount, 0.5);
  c = ParseFaultCommand("truncate 3", &message);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->fault, LinkFault::kTruncated);
  EXPECT_EQ(c->word, "truncate");
}

TEST(FaultCommandTest, WhatIsNotACommandIsNamed) {
  std::string message;
  EXPECT_FALSE(ParseFaultCommand("", &message));
  EXPECT_EQ(message, "empty command");
  EXPECT_FALSE(ParseFaultCommand("truncate x", &message));
  EXPECT_EQ(message, "'truncate x': the amount must be a number");
  EXPECT_FALSE(ParseFaultCommand("bad_checksum 1 2", &message));
  EXPECT_EQ(message, "'bad_checksum 1 2': too many words");
  EXPECT_FALSE(ParseFaultCommand("silence -1", &message));
  EXPECT_EQ(message, "'silence -1': the amount must be a non-negative number");
  EXPECT_FALSE(ParseFaultCommand("explode", &message));
  EXPECT_NE(message.find("unknown command 'explode'"), std::string::npos) << message;
}

TEST(PendingFaultsTest, PacketsInOrderGarbageOnceOutagesOnce) {
  PendingFaults faults;
  faults.Add(LinkFault::kBadChecksum, 2);
  faults.Add(LinkFault::kTruncated, 0.2);  // a count is at least 1
  EXPECT_EQ(faults.TakePacketFault(), LinkFault::kBadChecksum);
  EXPECT_EQ(faults.TakePacketFault(), LinkFault::kBadChecksum);
  EXPECT_EQ(faults.TakePacketFault(), LinkFault::kTruncated);
  EXPECT_EQ(faults.TakePacketFault(), std::nullopt);
  faults.Add(LinkFault::kGarbage, 3);
  EXPECT_EQ(faults.TakeGarbage(), 3);
  EXPECT_EQ(faults.TakeGarbage(), 0);
  faults.Add(LinkFault::kDisconnect, 0.0);  // unplugged for at least 10 ms
  faults.Add(LinkFault::kSilence, 1.5);
  double disconnect = 0, silence = 0;
  faults.TakeOutages(&disconnect, &silence);
  EXPECT_EQ(disconnect, 0.01);
  EXPECT_EQ(silence, 1.5);
  faults.TakeOutages(&disconnect, &silence);
  EXPECT_EQ(disconnect, 0.0);
  EXPECT_EQ(silence, 0.0);
}

}  // namespace
}  // namespace serial
}  // namespace bayes_imitation
