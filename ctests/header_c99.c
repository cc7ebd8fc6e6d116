/* The header compiles as strict C99 (-std=c99 -Wall -Wextra -pedantic -Werror) and links. */
#include <umesh.h>
#include <umesh.h> /* the include guard works */

#include <stdio.h>

int main(void) {
  umesh_status s = UMESH_OK;
  umesh_topology t;
  (void)t;
  printf("umesh %s (header %d.%d.%d), status %d\n", umesh_version_string(), UMESH_VERSION_MAJOR,
         UMESH_VERSION_MINOR, UMESH_VERSION_PATCH, (int)s);
  return UMESH_ERR_INTERNAL == 255 && UMESH_ERR_BUFFER_TOO_SMALL == 9 ? 0 : 1;
}
