#include <cstdlib>
int TestBTFParametricQuadricPatch(int, char*[])
{
  return EXIT_FAILURE;
}
