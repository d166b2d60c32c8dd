// GSL reports errors through a handler that aborts by default. The fit
// library checks every status code itself, so it switches that handler off
// (once, process-wide) before its first GSL call.
#pragma once

namespace tapsim {

void useGslStatusCodes();

}  // namespace tapsim
