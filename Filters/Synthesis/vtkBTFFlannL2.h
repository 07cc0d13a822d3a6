/**
 * @file   vtkBTFFlannL2.h
 * @brief  The squared Euclidean distance of vtkbtf::Synthesis's FLANN
 *         searches (private header, not installed).
 *
 * SquaredDistance sums the squares in a fixed order: 8 float lanes (which
 * the compiler vectorizes) over blocks of 256 values, the block sums in
 * double; differences are taken in the wider of the two types. The result
 * depends on the values only, not on the threads. VectorizedL2 is FLANN's
 * L2 with it (FLANN's own is a scalar loop).
 */

#ifndef vtkBTFFlannL2_h
#define vtkBTFFlannL2_h

#include <flann/flann.hpp>

#include <algorithm>
#include <cstddef>

namespace vtkbtf
{
namespace synthesis
{
template <typename A, typename B>
double SquaredDistance(const A* a, const B* b, std::size_t dim)
{
  using Wide = decltype(A() - B());
  double total = 0.0;
  std::size_t d = 0;
  while (d < dim)
  {
    const std::size_t end = std::min(dim, d + 256);
    float lanes[8] = { 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f };
    for (; d + 8 <= end; d += 8)
    {
      for (int j = 0; j < 8; ++j)
      {
        const float t =
          static_cast<float>(static_cast<Wide>(a[d + j]) - static_cast<Wide>(b[d + j]));
        lanes[j] += t * t;
      }
    }
    for (; d < end; ++d)
    {
      const float t = static_cast<float>(static_cast<Wide>(a[d]) - static_cast<Wide>(b[d]));
      lanes[0] += t * t;
    }
    total += ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) +
      ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
  }
  return total;
}

struct VectorizedL2 : public flann::L2<float>
{
  template <typename Iterator1, typename Iterator2>
  ResultType operator()(Iterator1 a, Iterator2 b, std::size_t size, ResultType = -1) const
  {
    return static_cast<ResultType>(SquaredDistance(&a[0], &b[0], size));
  }
};
}
}

#endif
