#include <cstdlib>
int TestBTFHeightFieldSourceShadow(int, char*[])
{
  return EXIT_FAILURE;
}
