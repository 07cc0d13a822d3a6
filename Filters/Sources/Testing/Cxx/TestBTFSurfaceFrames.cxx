#include <cstdlib>
int TestBTFSurfaceFrames(int, char*[])
{
  return EXIT_FAILURE;
}
