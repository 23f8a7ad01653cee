/* swing_status.h - the one status enum shared by every swingopt module.
 * 0 is success, positive values are benign outcomes, negative values are errors. */
#ifndef SWING_STATUS_H
#define SWING_STATUS_H

typedef enum swing_status {
    SWING_STATUS_OK = 0,
    SWING_STATUS_DONE = 1,         /* runtime: t >= t_f, holding the final state */
    SWING_STATUS_SATURATED = 2,    /* runtime: a torque command was clipped to its limit */

    SWING_STATUS_EINVAL = -1,      /* an argument is invalid (NULL, size, range) */
    SWING_STATUS_EFORMAT = -2,     /* parameter set: wrong format tag or version */
    SWING_STATUS_ECHECKSUM = -3,   /* parameter set: checksum mismatch */
    SWING_STATUS_ENONFINITE = -4,  /* a value is NaN or infinite */
    SWING_STATUS_ERANGE = -5,      /* a value is out of its allowed range */
    SWING_STATUS_EFAULT = -6,      /* runtime: latched fault, safe command issued */
    SWING_STATUS_ETRACKING = -7,   /* runtime: tracking-error watchdog tripped (latched) */
    SWING_STATUS_EPARSE = -8,      /* task file: syntax or semantic error */
    SWING_STATUS_EIO = -9,         /* a file could not be read or written */
    SWING_STATUS_ENOMEM = -10,     /* caller-provided memory too small / allocation failed */
    SWING_STATUS_ENUMERIC = -11    /* numerical failure (singular matrix, no convergence) */
} swing_status;

/* Human-readable name of a status; never NULL, bounds-checked. */
const char *swing_status_str(int status);

#endif
