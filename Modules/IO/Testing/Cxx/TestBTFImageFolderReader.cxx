// SCAFFOLD: placeholder until the test is written; it fails on purpose.
#include <cstdlib>
int TestBTFImageFolderReader(int, char*[])
{
  return EXIT_FAILURE;
}
