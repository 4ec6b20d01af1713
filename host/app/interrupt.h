// SIGINT and SIGTERM during a render: the handler only records the signal; the render loop stops after
// the sample in flight, and the caller writes the image and a checkpoint before exiting.
#pragma once

namespace hollow {

void installInterruptHandlers();
// The signal received (SIGINT, SIGTERM), or 0.
int interruptSignal();

}  // namespace hollow
