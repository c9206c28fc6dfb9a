// The simulator's lean vector operations against SUNDIALS' own serial implementation, which they
// replace: the same results on random vectors, including every aliasing CVODE uses (a result
// written over one of its operands).
#include "flexarm/simulate/sundials_operations.hpp"

#include <gtest/gtest.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace flexarm {
namespace {

class LeanVectorOperations : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    SUNContext_Create(nullptr, &context_);
    lean_ = N_VNew_Serial(GetParam(), context_);
    detail::useLeanVectorOperations(lean_);
    plain_ = N_VNew_Serial(GetParam(), context_);
  }
  void TearDown() override {
    for (N_Vector v : vectors_) {
      N_VDestroy(v);
    }
    N_VDestroy(lean_);
    N_VDestroy(plain_);
    SUNContext_Free(&context_);
  }
  // A pair: the same random numbers in a lean vector and in a plain serial one.
  struct Pair {
    N_Vector lean, plain;
  };
  Pair pair(bool positive = false) {
    Pair p{N_VClone(lean_), N_VClone(plain_)};
    vectors_.push_back(p.lean);
    vectors_.push_back(p.plain);
    std::uniform_real_distribution<double> value(positive ? 0.1 : -2.0, 2.0);
    for (int i = 0; i < GetParam(); ++i) {
      NV_Ith_S(p.lean, i) = NV_Ith_S(p.plain, i) = value(random_);
    }
    return p;
  }
  static void expectEqual(const Pair& p) {
    for (sunindextype i = 0; i < NV_LENGTH_S(p.lean); ++i) {
      EXPECT_DOUBLE_EQ(NV_Ith_S(p.lean, i), NV_Ith_S(p.plain, i)) << "element " << i;
    }
  }
  N_Vector lean_ = nullptr;

 private:
  SUNContext context_ = nullptr;
  N_Vector plain_ = nullptr;
  std::vector<N_Vector> vectors_;
  std::mt19937 random_{7};
};

TEST_P(LeanVectorOperations, ClonesInheritTheOperations) {
  N_Vector clone = N_VClone(lean_);
  EXPECT_EQ(clone->ops->nvlinearsum, lean_->ops->nvlinearsum);
  EXPECT_NE(clone->ops->nvlinearsum, &N_VLinearSum_Serial);
  N_VDestroy(clone);
}

TEST_P(LeanVectorOperations, ElementWiseOperationsMatchTheSerialOnes) {
  for (int alias = 0; alias < 3; ++alias) {  // z separate, z = x, z = y
    Pair x = pair(), y = pair(), z = pair();
    Pair& out = alias == 0 ? z : alias == 1 ? x : y;
    N_VLinearSum(0.7, x.lean, -1.3, y.lean, out.lean);
    N_VLinearSum(0.7, x.plain, -1.3, y.plain, out.plain);
    expectEqual(out);
    N_VLinearSum(1.0, x.lean, 1.0, y.lean, out.lean);
    N_VLinearSum(1.0, x.plain, 1.0, y.plain, out.plain);
    expectEqual(out);
    N_VLinearSum(-1.0, x.lean, 2.5, y.lean, out.lean);
    N_VLinearSum(-1.0, x.plain, 2.5, y.plain, out.plain);
    expectEqual(out);
    N_VProd(x.lean, y.lean, out.lean);
    N_VProd(x.plain, y.plain, out.plain);
    expectEqual(out);
  }
  Pair x = pair(), y = pair(true), z = pair();
  N_VDiv(x.lean, y.lean, z.lean);
  N_VDiv(x.plain, y.plain, z.plain);
  expectEqual(z);
  N_VScale(-3.25, x.lean, z.lean);
  N_VScale(-3.25, x.plain, z.plain);
  expectEqual(z);
  N_VScale(0.5, x.lean, x.lean);
  N_VScale(0.5, x.plain, x.plain);
  expectEqual(x);
  N_VAbs(x.lean, z.lean);
  N_VAbs(x.plain, z.plain);
  expectEqual(z);
  N_VInv(y.lean, z.lean);
  N_VInv(y.plain, z.plain);
  expectEqual(z);
  N_VAddConst(x.lean, 0.125, z.lean);
  N_VAddConst(x.plain, 0.125, z.plain);
  expectEqual(z);
  N_VConst(4.5, z.lean);
  N_VConst(4.5, z.plain);
  expectEqual(z);
}

TEST_P(LeanVectorOperations, NormsAndDotProductsMatchTheSerialOnes) {
  Pair x = pair(), w = pair(true);
  const double tolerance = 1e-15 * GetParam();
  EXPECT_NEAR(N_VWrmsNorm(x.lean, w.lean), N_VWrmsNorm(x.plain, w.plain),
              tolerance * N_VWrmsNorm(x.plain, w.plain));
  EXPECT_NEAR(N_VDotProd(x.lean, w.lean), N_VDotProd(x.plain, w.plain),
              tolerance * N_VL1Norm(x.plain) * 2.0);
  EXPECT_EQ(N_VMaxNorm(x.lean), N_VMaxNorm(x.plain));
  EXPECT_NEAR(x.lean->ops->nvwsqrsumlocal(x.lean, w.lean), N_VWSqrSumLocal_Serial(x.plain, w.plain),
              tolerance * N_VWSqrSumLocal_Serial(x.plain, w.plain));
}

TEST_P(LeanVectorOperations, FusedOperationsMatchTheSerialOnes) {
  for (int count : {1, 2, 3, 6, 8}) {
    for (bool into_first : {false, true}) {
      std::vector<Pair> xs;
      for (int k = 0; k < count; ++k) {
        xs.push_back(pair());
      }
      Pair z = into_first ? xs[0] : pair();
      std::vector<double> c;
      for (int k = 0; k < count; ++k) {
        c.push_back(0.3 * k - 0.7);
      }
      std::vector<N_Vector> lean, plain;
      for (const Pair& p : xs) {
        lean.push_back(p.lean);
        plain.push_back(p.plain);
      }
      EXPECT_EQ(N_VLinearCombination(count, c.data(), lean.data(), z.lean), 0);
      N_VLinearCombination_Serial(count, c.data(), plain.data(), z.plain);
      for (sunindextype i = 0; i < NV_LENGTH_S(z.lean); ++i) {
        EXPECT_NEAR(NV_Ith_S(z.lean, i), NV_Ith_S(z.plain, i), 1e-15 * count * 4.0);
      }
    }
  }
  for (int count : {1, 3, 5}) {
    for (int alias = 0; alias < 3; ++alias) {  // Z_k separate, Z_k = Y_k, Z_0 = x
      Pair x = pair();
      std::vector<Pair> ys, zs;
      std::vector<double> a;
      for (int k = 0; k < count; ++k) {
        ys.push_back(pair());
        zs.push_back(alias == 1 ? ys.back() : (alias == 2 && k == 0 ? x : pair()));
        a.push_back(1.1 - 0.4 * k);
      }
      std::vector<N_Vector> yl, yp, zl, zp;
      for (int k = 0; k < count; ++k) {
        yl.push_back(ys[k].lean);
        yp.push_back(ys[k].plain);
        zl.push_back(zs[k].lean);
        zp.push_back(zs[k].plain);
      }
      EXPECT_EQ(N_VScaleAddMulti(count, a.data(), x.lean, yl.data(), zl.data()), 0);
      N_VScaleAddMulti_Serial(count, a.data(), x.plain, yp.data(), zp.data());
      for (const Pair& z : zs) {
        expectEqual(z);
      }
    }
  }
}

// 12: the paper's arm (2n); 7 and 33: lengths that are no multiple of a SIMD width.
INSTANTIATE_TEST_SUITE_P(Lengths, LeanVectorOperations, ::testing::Values(1, 7, 12, 33));

}  // namespace
}  // namespace flexarm

namespace flexarm {
namespace {

TEST(LeanDenseMatrixOperations, CopyAndScaleAddIdentityMatchTheDenseOnes) {
  SUNContext context = nullptr;
  SUNContext_Create(nullptr, &context);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  for (sunindextype size : {1, 5, 12}) {
    SUNMatrix lean = SUNDenseMatrix(size, size, context);
    detail::useLeanDenseMatrixOperations(lean);
    SUNMatrix plain = SUNDenseMatrix(size, size, context);
    for (sunindextype k = 0; k < size * size; ++k) {
      SM_DATA_D(lean)[k] = SM_DATA_D(plain)[k] = value(random);
    }
    SUNMatrix lean_copy = SUNDenseMatrix(size, size, context);
    SUNMatrix plain_copy = SUNDenseMatrix(size, size, context);
    EXPECT_EQ(SUNMatCopy(lean, lean_copy), SUNMAT_SUCCESS);
    SUNMatCopy_Dense(plain, plain_copy);
    EXPECT_EQ(SUNMatScaleAddI(-0.37, lean), SUNMAT_SUCCESS);
    SUNMatScaleAddI_Dense(-0.37, plain);
    for (sunindextype k = 0; k < size * size; ++k) {
      EXPECT_EQ(SM_DATA_D(lean_copy)[k], SM_DATA_D(plain_copy)[k]);
      EXPECT_EQ(SM_DATA_D(lean)[k], SM_DATA_D(plain)[k]);
    }
    SUNMatrix wrong_shape = SUNDenseMatrix(size + 1, size, context);
    EXPECT_NE(SUNMatCopy(lean, wrong_shape), SUNMAT_SUCCESS);
    for (SUNMatrix m : {lean, plain, lean_copy, plain_copy, wrong_shape}) {
      SUNMatDestroy(m);
    }
  }
  SUNContext_Free(&context);
}

}  // namespace
}  // namespace flexarm
