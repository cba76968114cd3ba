/*
** adapt_edge.hpp -- the one rule for C++ shims (tinygltf, tinyobjloader,
** Recast/Detour): no exception crosses an extern "C" edge or a function
** pointer called from C. Every such entry point is written as
**
**   ADAPT_EDGE_TRY
**     ... body ...
**   ADAPT_EDGE_CATCH(err, "navmesh", fallback)
**
** which turns std::bad_alloc into ADAPT_ERR_NOMEM, any other exception into
** ADAPT_ERR_INVALID naming `what` (and e.what() when there is one), and
** returns fallback. err may be NULL. For void functions use
** ADAPT_EDGE_CATCH_VOID(err, what).
*/
#ifndef ADAPT_EDGE_HPP
#define ADAPT_EDGE_HPP

#include <exception>
#include <new>

extern "C" {
#include "core/adapt_status.h"
}

#define ADAPT_EDGE_TRY try {
#define ADAPT_EDGE_HANDLERS_(err, what_, ret)                                                          \
  }                                                                                                    \
  catch (const std::bad_alloc &) {                                                                     \
    adapt_error_set((err), ADAPT_ERR_NOMEM, "%s: out of memory", (what_));                             \
    ret;                                                                                               \
  }                                                                                                    \
  catch (const std::exception &adapt_edge_e_) {                                                        \
    adapt_error_set((err), ADAPT_ERR_INVALID, "%s: unexpected error (%s)", (what_), adapt_edge_e_.what()); \
    ret;                                                                                               \
  }                                                                                                    \
  catch (...) {                                                                                        \
    adapt_error_set((err), ADAPT_ERR_INVALID, "%s: unexpected error", (what_));                        \
    ret;                                                                                               \
  }
#define ADAPT_EDGE_CATCH(err, what_, fallback) ADAPT_EDGE_HANDLERS_(err, what_, return (fallback))
#define ADAPT_EDGE_CATCH_VOID(err, what_) ADAPT_EDGE_HANDLERS_(err, what_, return)

#endif
