#include "GslStatus.h"

#include <gsl/gsl_errno.h>

namespace tapsim {

void useGslStatusCodes() {
    static const bool done = [] {
        gsl_set_error_handler_off();
        return true;
    }();
    (void)done;
}

}  // namespace tapsim
