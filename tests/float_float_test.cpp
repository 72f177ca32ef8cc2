// The float-float primitives of kernels/extended_real.cl, run on the device and checked
// against double on adversarial inputs: cancellations (a + b with b within a few ulps of
// -a), operands 30 orders of magnitude apart, exponents from 2^-60 to 2^60, squares of
// roots, zeros. Each input is a pair hi + lo that double holds exactly, so double's
// result is within 2^-53 of the exact one, and the bound each operation must keep is
// relative to it. Float-float has float's exponent range, and its 48 bits only where the
// low parts stay normal floats: values of at least kSmallestFull (2^-78) in magnitude,
// which is where the checks apply (a sum may take a smaller addend: it only rounds).
#include "host/opencl/kernel_source.h"
#include "host/render/program_config.h"
#include "host/scene/scene.h"
#include "opencl_test_device.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace rc {
namespace {

// One work-item per RC_LANES cases, structure of arrays: a_hi, a_lo, b_hi, b_lo, each
// `count` long; the results the same way, hi then lo, for each operation in turn.
const char* const kTestKernel = R"(
#if RC_LANES == 1
#define TEST_LOAD(p) (*(p))
#else
#define TEST_LOAD(p) RC_CAT(vload, RC_LANES)(0, (p))
#endif

void store_pair(xreal x, __global float* out, uint op, uint count, uint first)
{
    RC_STORE(x.hi, out + (2 * op) * count + first);
    RC_STORE(x.lo, out + (2 * op + 1) * count + first);
}

__kernel void float_float_ops(__global const float* in, __global float* out, uint count)
{
    const uint first = (uint)get_global_id(0) * RC_LANES;
    const xreal a = xr_make(TEST_LOAD(in + first), TEST_LOAD(in + count + first));
    const xreal b = xr_make(TEST_LOAD(in + 2 * count + first), TEST_LOAD(in + 3 * count + first));
    store_pair(xr_add(a, b), out, 0, count, first);
    store_pair(xr_sub(a, b), out, 1, count, first);
    store_pair(xr_mul(a, b), out, 2, count, first);
    store_pair(xr_div(a, b), out, 3, count, first);
    store_pair(xr_sqrt(xr_select(a, xr_neg(a), xr_sign_negative(a))), out, 4, count, first);
}
)";

enum Op { kAdd, kSub, kMul, kDiv, kSqrt, kOps };
constexpr double kSmallestFull = 0x1p-78; // hi 2^-78: lo down to 2^-126, float's least normal
constexpr double kLargestChecked = 0x1p100;
const char* const kOpNames[] = {"add", "sub", "mul", "div", "sqrt"};
// Relative error bounds: float-float keeps about 46 of its 48 bits through one operation.
constexpr double kBound[] = {0x1p-45, 0x1p-45, 0x1p-44, 0x1p-43, 0x1p-44};

struct Pair {
    float hi, lo;
    double value() const { return double(hi) + double(lo); }
};

// Uniform in [low, high) from the engine's bits alone, the same on every standard library.
class Uniform {
public:
    explicit Uniform(unsigned seed) : engine_(seed) {}
    double operator()(double low, double high)
    {
        constexpr int kMantissaBits = 53;
        const double unit = double(engine_() >> (64 - kMantissaBits)) * 0x1p-53;
        return low + (high - low) * unit;
    }

private:
    std::mt19937_64 engine_;
};

Pair split(double x)
{
    const float hi = float(x);
    return {hi, float(x - double(hi))};
}

// Inputs chosen to break a careless implementation, each as (a, b).
std::vector<std::pair<double, double>> adversarialInputs()
{
    std::vector<std::pair<double, double>> cases;
    Uniform uniform(2026);
    for (int k = 0; k < 256; ++k) {
        const double scale = std::ldexp(1.0, int(uniform(-60, 60)));
        const double a = uniform(0.5, 2) * scale * (k % 2 ? -1 : 1);
        // b within a few float-float ulps of -a: the high parts cancel exactly
        const double nearly = -a * (1 + uniform(-1, 1) * 0x1p-40);
        cases.emplace_back(a, nearly);
        // 30 orders of magnitude apart, both ways
        cases.emplace_back(a, a * 1e-30 * uniform(0.5, 2));
        cases.emplace_back(a * 1e-15, a * 1e15 * uniform(0.5, 2));
        cases.emplace_back(a * 1e15, -a * 1e-15 * uniform(0.5, 2));
        // ordinary values with all 48 bits in use
        cases.emplace_back(uniform(-1e6, 1e6), uniform(-1e6, 1e6));
    }
    // the squares and roots the intersection forms: r^2 - |l|^2 near a tangent
    const double r = 100000.001;
    cases.emplace_back(r * r, -(r * r) * (1 - 0x1p-45));
    cases.emplace_back(0.0, 3.0);  // zero
    cases.emplace_back(1.0, 1.0);  // exact
    cases.emplace_back(2.0, -2.0); // exact cancellation to zero
    return cases;
}

bool fullPrecision(double x)
{
    return x == 0 || (std::abs(x) >= kSmallestFull && std::abs(x) <= kLargestChecked);
}

// Whether float-float promises its bound for `op` on these operands: every value it
// forms with both parts normal.
bool withinDomain(Op op, double a, double b, double exact)
{
    if (!fullPrecision(a) || !fullPrecision(exact))
        return false;
    return op == kAdd || op == kSub || op == kSqrt || fullPrecision(b);
}

double exactResult(Op op, double a, double b)
{
    switch (op) {
    case kAdd:
        return a + b;
    case kSub:
        return a - b;
    case kMul:
        return a * b;
    case kDiv:
        return a / b;
    case kSqrt:
        return std::sqrt(std::abs(a));
    case kOps:
        break;
    }
    return 0;
}

class FloatFloat : public ::testing::TestWithParam<unsigned> {};

TEST_P(FloatFloat, PrimitivesMatchDoubleOnAdversarialInputs)
{
    RC_REQUIRE_DEVICE(device);
    const unsigned lanes = GetParam();
    ProgramRequest request;
    request.lanes = lanes;
    request.extended = ExtendedPath::FloatFloat;
    const ProgramConfig config = configureProgram(as4Scene(), device, request);
    std::cout << "  lanes " << lanes << ", fused multiply-add "
              << (config.fused_multiply_add ? "yes" : "no (Dekker's split)") << "\n";

    std::vector<std::pair<Pair, Pair>> inputs;
    for (const auto& [a, b] : adversarialInputs())
        inputs.emplace_back(split(a), split(b));
    while (inputs.size() % lanes)
        inputs.push_back(inputs.front());
    const std::size_t n = inputs.size();
    std::vector<float> in(4 * n);
    for (std::size_t k = 0; k < n; ++k) {
        in[k] = inputs[k].first.hi;
        in[n + k] = inputs[k].first.lo;
        in[2 * n + k] = inputs[k].second.hi;
        in[3 * n + k] = inputs[k].second.lo;
    }

    const cl::Context context(device);
    cl::Program program(context, kernelSource() + kTestKernel);
    program.build({device}, buildOptions(config).c_str());
    cl::Kernel kernel(program, "float_float_ops");
    cl::Buffer in_buffer(context, CL_MEM_READ_ONLY | CL_MEM_COPY_HOST_PTR,
                         in.size() * sizeof(float), in.data());
    cl::Buffer out_buffer(context, CL_MEM_WRITE_ONLY, 2 * kOps * n * sizeof(float));
    kernel.setArg(0, in_buffer);
    kernel.setArg(1, out_buffer);
    kernel.setArg(2, cl_uint(n));
    cl::CommandQueue queue(context, device);
    queue.enqueueNDRangeKernel(kernel, cl::NullRange, cl::NDRange(n / lanes), cl::NullRange);
    std::vector<float> out(2 * kOps * n);
    queue.enqueueReadBuffer(out_buffer, CL_TRUE, 0, out.size() * sizeof(float), out.data());

    for (int op = 0; op < kOps; ++op) {
        double worst = 0;
        std::size_t checked = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const double a = inputs[k].first.value(), b = inputs[k].second.value();
            const double exact = exactResult(Op(op), a, b);
            if (!withinDomain(Op(op), a, b, exact))
                continue;
            ++checked;
            const Pair got{out[(2 * op) * n + k], out[(2 * op + 1) * n + k]};
            // relative to the result; an exact zero must come out as zero
            const double error = std::abs(got.value() - exact);
            const double relative = exact == 0 ? error : error / std::abs(exact);
            worst = std::max(worst, relative);
            EXPECT_LE(relative, kBound[op])
                << kOpNames[op] << "(" << a << ", " << b << "): got " << got.value() << " ("
                << got.hi << " + " << got.lo << "), exact " << exact;
            // normalised: lo no more than half an ulp of hi
            EXPECT_LE(std::abs(double(got.lo)),
                      std::abs(double(got.hi)) * std::ldexp(1.0, -24) * 1.0000001)
                << kOpNames[op] << "(" << a << ", " << b << ")";
        }
        std::cout << "  " << kOpNames[op] << ": worst relative error " << worst << " (bound "
                  << kBound[op] << ") over " << checked << " cases\n";
        EXPECT_GE(checked, n / 2) << kOpNames[op] << ": too few cases within the domain";
    }
}

INSTANTIATE_TEST_SUITE_P(Lanes, FloatFloat, ::testing::Values(1u, 4u, 16u));

} // namespace
} // namespace rc
