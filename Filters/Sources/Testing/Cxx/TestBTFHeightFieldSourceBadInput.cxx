#include <cstdlib>
int TestBTFHeightFieldSourceBadInput(int, char*[])
{
  return EXIT_FAILURE;
}
