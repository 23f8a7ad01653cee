/* swing_status.c - names of the shared status codes. */
#include "swing_status.h"

const char *swing_status_str(int status)
{
    switch (status) {
    case SWING_STATUS_OK: return "ok";
    case SWING_STATUS_DONE: return "done (past t_f)";
    case SWING_STATUS_SATURATED: return "torque saturated";
    case SWING_STATUS_EINVAL: return "invalid argument";
    case SWING_STATUS_EFORMAT: return "bad parameter format tag";
    case SWING_STATUS_ECHECKSUM: return "parameter checksum mismatch";
    case SWING_STATUS_ENONFINITE: return "non-finite value";
    case SWING_STATUS_ERANGE: return "value out of range";
    case SWING_STATUS_EFAULT: return "latched sensor fault";
    case SWING_STATUS_ETRACKING: return "tracking-error watchdog tripped";
    case SWING_STATUS_EPARSE: return "task file error";
    case SWING_STATUS_EIO: return "I/O error";
    case SWING_STATUS_ENOMEM: return "out of memory";
    case SWING_STATUS_ENUMERIC: return "numerical failure";
    default: return "unknown status";
    }
}
