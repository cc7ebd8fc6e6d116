/* The checks of the C tests: count every check, report each failure with the last error. */
#ifndef UMESH_CTESTS_CHECK_H
#define UMESH_CTESTS_CHECK_H

#include <umesh.h>

#include <stdio.h>
#include <string.h>

static int failures = 0;
static int checks = 0;

#define CHECK(cond)                                                                          \
  do {                                                                                       \
    ++checks;                                                                                \
    if (!(cond)) {                                                                           \
      ++failures;                                                                            \
      fprintf(stderr, "%s:%d: CHECK failed: %s (last error: \"%s\")\n", __FILE__, __LINE__, \
              #cond, umesh_last_error_message());                                            \
    }                                                                                        \
  } while (0)

/* The call failed with `status`, and the message mentions `needle`. */
#define CHECK_ERR(call, status, needle)                                                      \
  do {                                                                                       \
    umesh_status s_ = (call);                                                                \
    CHECK(s_ == (status));                                                                   \
    CHECK(strstr(umesh_last_error_message(), (needle)) != NULL);                             \
  } while (0)

#endif
