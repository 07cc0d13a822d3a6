// SCAFFOLD: placeholder until the test is written; it fails on purpose.
#include <cstdlib>
int TestBTFUBO2014Reader(int, char*[])
{
  return EXIT_FAILURE;
}
