#include <cstdlib>
int TestBTFHeightFieldSourceDirections(int, char*[])
{
  return EXIT_FAILURE;
}
