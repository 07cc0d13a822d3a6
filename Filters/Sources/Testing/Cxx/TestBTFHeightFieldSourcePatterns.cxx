#include <cstdlib>
int TestBTFHeightFieldSourcePatterns(int, char*[])
{
  return EXIT_FAILURE;
}
