/**
 * @file   vtkBTFFlannL2.h
 * @brief  The squared Euclidean distance of vtkbtf::Synthesis's FLANN
 *         searches (private header, not installed).
 *
 * SquaredDistance sums the squares in a fixed order: 8 float lanes over
 * blocks of 256 values, the block sums in double; differences are taken in
 * the wider of the two types. The result depends on the values only, not
 * on the threads. With GCC or Clang the 8 lanes are one vector of the
 * compiler's vector extension (the same lane-wise operations as the plain
 * loop, so the same sums: left to itself, GCC 12 vectorized the loop across
 * blocks of 8 with shuffles, at a third of the speed). VectorizedL2 is
 * FLANN's L2 with it (FLANN's own is a scalar loop).
 */

#ifndef vtkBTFFlannL2_h
#define vtkBTFFlannL2_h

#include <flann/flann.hpp>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <type_traits>

namespace vtkbtf
{
namespace synthesis
{
namespace detail
{
template <typename T>
constexpr bool IsFloatOrDouble = std::is_same<T, float>::value || std::is_same<T, double>::value;

// The vector extension where the compiler has __builtin_convertvector (GCC
// 9 has it without __has_builtin, and takes the plain loop below).
#if defined(__has_builtin)
#if __has_builtin(__builtin_convertvector)
#define vtkBTFFlannL2_Vectors
#endif
#endif
#ifdef vtkBTFFlannL2_Vectors
typedef float Float8 __attribute__((vector_size(32)));
typedef double Double8 __attribute__((vector_size(64)));

// 8 values from p, as doubles (through a reference: a vector passed or
// returned by value would change the ABI without AVX).
template <typename T>
void Widen(const T* p, Double8& w)
{
  if constexpr (std::is_same<T, float>::value)
  {
    Float8 v;
    std::memcpy(&v, p, sizeof(v));
    w = __builtin_convertvector(v, Double8);
  }
  else
  {
    std::memcpy(&w, p, sizeof(w));
  }
}

// The squares of the (float) differences of a and b, taken in Wide, summed
// lane by lane over the blocks of 8 from d to end, into lanes.
template <typename Wide, typename A, typename B>
void AddBlocks(const A* a, const B* b, std::size_t& d, std::size_t end, float lanes[8])
{
  constexpr bool floats = std::is_same<Wide, float>::value && std::is_same<A, float>::value &&
    std::is_same<B, float>::value;
  constexpr bool doubles =
    std::is_same<Wide, double>::value && IsFloatOrDouble<A> && IsFloatOrDouble<B>;
  Float8 sum;
  std::memcpy(&sum, lanes, sizeof(sum));
  for (; d + 8 <= end; d += 8)
  {
    Float8 t;
    if constexpr (floats)
    {
      Float8 vb;
      std::memcpy(&t, a + d, sizeof(t));
      std::memcpy(&vb, b + d, sizeof(vb));
      t -= vb;
    }
    else if constexpr (doubles)
    {
      Double8 wa, wb;
      Widen(a + d, wa);
      Widen(b + d, wb);
      t = __builtin_convertvector(wa - wb, Float8);
    }
    else
    {
      for (int j = 0; j < 8; ++j)
      {
        t[j] = static_cast<float>(static_cast<Wide>(a[d + j]) - static_cast<Wide>(b[d + j]));
      }
    }
    sum += t * t;
  }
  std::memcpy(lanes, &sum, sizeof(sum));
}
#else
template <typename Wide, typename A, typename B>
void AddBlocks(const A* a, const B* b, std::size_t& d, std::size_t end, float lanes[8])
{
  for (; d + 8 <= end; d += 8)
  {
    for (int j = 0; j < 8; ++j)
    {
      const float t = static_cast<float>(static_cast<Wide>(a[d + j]) - static_cast<Wide>(b[d + j]));
      lanes[j] += t * t;
    }
  }
}
#endif
#undef vtkBTFFlannL2_Vectors
}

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
    detail::AddBlocks<Wide>(a, b, d, end, lanes);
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
