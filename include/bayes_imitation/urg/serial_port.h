#ifndef BAYES_IMITATION_URG_SERIAL_PORT_H_
#define BAYES_IMITATION_URG_SERIAL_PORT_H_

// The serial port moved to bayes_imitation_serial, shared with the ARCOS base
// driver; the URG code keeps its names.
#include "bayes_imitation/serial/serial_port.h"

namespace bayes_imitation {
namespace urg {

using serial::ReadStatus;
using serial::SerialPort;
using serial::TransportInterface;

}  // namespace urg
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_URG_SERIAL_PORT_H_
