/*
** adapt_status.c -- error records.
*/
#include "core/adapt_status.h"

#include <stdarg.h>
#include <stdio.h>

adapt_status adapt_error_set(adapt_error *err, adapt_status status, const char *fmt, ...) {
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    err->status = status;
  }
  return status;
}

void adapt_error_clear(adapt_error *err) {
  if (err) { err->status = ADAPT_OK; err->message[0] = '\0'; }
}

const char *adapt_status_name(adapt_status s) {
  switch (s) {
    case ADAPT_OK: return "ok";
    case ADAPT_ERR_INVALID: return "invalid";
    case ADAPT_ERR_NOMEM: return "out of memory";
    case ADAPT_ERR_IO: return "i/o error";
    case ADAPT_ERR_FORMAT: return "format error";
    case ADAPT_ERR_UNSUPPORTED: return "unsupported";
    case ADAPT_ERR_NOT_FOUND: return "not found";
    case ADAPT_ERR_BUFFER: return "buffer too small";
  }
  return "unknown";
}
