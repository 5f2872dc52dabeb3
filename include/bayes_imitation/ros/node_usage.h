#ifndef BAYES_IMITATION_ROS_NODE_USAGE_H_
#define BAYES_IMITATION_ROS_NODE_USAGE_H_

#include <cstdio>
#include <cstring>

namespace bayes_imitation {

// Prints `usage` to stdout and returns true when the command line has -h or
// --help. Nodes call it before ros::init, so --help works without a master.
inline bool PrintUsageIfAsked(int argc, char** argv, const char* usage) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(usage, stdout);
      return true;
    }
  }
  return false;
}

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_ROS_NODE_USAGE_H_
