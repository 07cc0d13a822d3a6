#include <cstdlib>
int TestBTFHeightFieldSourceMasking(int, char*[])
{
  return EXIT_FAILURE;
}
