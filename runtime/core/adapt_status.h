/*
** adapt_status.h -- the one status type and the error record every loader and
** builder fills in.
**
** Functions that can fail for reasons outside the caller's control (a file, a
** malformed asset) take an `adapt_error *err` (may be NULL) and return NULL or
** false on failure after writing a one-line message that names the file, node
** or field at fault. Programming errors (a NULL where the contract forbids it)
** are asserted, not reported.
*/
#ifndef ADAPT_STATUS_H
#define ADAPT_STATUS_H

#include <stddef.h>

typedef enum adapt_status {
  ADAPT_OK = 0,
  ADAPT_ERR_INVALID,     /* bad argument or malformed description */
  ADAPT_ERR_NOMEM,
  ADAPT_ERR_IO,          /* a file could not be read or written */
  ADAPT_ERR_FORMAT,      /* a file was read but its content is wrong */
  ADAPT_ERR_UNSUPPORTED, /* valid input that this runtime does not handle */
  ADAPT_ERR_NOT_FOUND,   /* a named thing (clip, joint, asset) does not exist */
  ADAPT_ERR_BUFFER       /* an output buffer was too small */
} adapt_status;

#define ADAPT_ERROR_MAX 512

typedef struct adapt_error {
  adapt_status status;
  char message[ADAPT_ERROR_MAX];
} adapt_error;

/* printf-style; a no-op when err is NULL. Returns status for chaining. */
adapt_status adapt_error_set(adapt_error *err, adapt_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
void adapt_error_clear(adapt_error *err);
const char *adapt_status_name(adapt_status status);

#endif
