#include <cstdlib>
int TestBTFHeightFieldSourceDeterminism(int, char*[])
{
  return EXIT_FAILURE;
}
