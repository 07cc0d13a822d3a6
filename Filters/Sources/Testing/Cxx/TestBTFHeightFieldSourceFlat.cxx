#include <cstdlib>
int TestBTFHeightFieldSourceFlat(int, char*[])
{
  return EXIT_FAILURE;
}
