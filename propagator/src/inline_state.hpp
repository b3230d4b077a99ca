#pragma once
// Internal: the state the Boost.Odeint integrators work on when it fits, a run-time
// length over inline storage, and the algebra that loops over it (why, and what it
// saves: propagator/NOTES.md).

#include "ocpaudit/core/model.hpp"

#include <boost/numeric/odeint/algebra/default_operations.hpp>
#include <boost/numeric/odeint/util/is_resizeable.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <tuple>
#include <type_traits>
#include <utility>

namespace ocpaudit::detail {

/// NOTE: the largest state the audit integrates: a model's state and its
/// state-transition matrix, nx + nx^2 for nx = max_model_states (272 doubles).
/// A longer state goes to std::vector (odeint_integrator.cpp).
inline constexpr std::size_t inline_state_capacity =
    static_cast<std::size_t>(max_model_states) + static_cast<std::size_t>(max_model_states * max_model_states);

/// A vector of doubles whose length is set at run time, up to inline_state_capacity,
/// stored in the object itself.
///
/// Contract:
/// - a range of size() doubles (begin, end, data, operator[]), resizable like
///   std::vector: elements a resize adds are 0, the others keep their values;
/// - a copy copies size() elements only;
/// - resize past inline_state_capacity is a programming error (asserted).
class inline_state {
public:
    using value_type = double;
    using iterator = double*;
    using const_iterator = const double*;
    using size_type = std::size_t;

    // NOTE: user-provided, so that value-initialisation (odeint's state_wrapper
    // does it for every buffer) does not zero the whole capacity.
    inline_state() {}
    explicit inline_state(size_type n) { resize(n); }
    template <class Iterator>
    inline_state(Iterator first, Iterator last)
    {
        resize(static_cast<size_type>(std::distance(first, last)));
        std::copy(first, last, m_data);
    }
    inline_state(const inline_state& other) : m_size(other.m_size) { std::copy_n(other.m_data, m_size, m_data); }
    inline_state& operator=(const inline_state& other)
    {
        m_size = other.m_size;
        std::copy_n(other.m_data, m_size, m_data);
        return *this;
    }

    [[nodiscard]] size_type size() const { return m_size; }
    void resize(size_type n)
    {
        assert(n <= inline_state_capacity);
        if (n > m_size) std::fill(m_data + m_size, m_data + n, 0.0);
        m_size = n;
    }

    [[nodiscard]] double* data() { return m_data; }
    [[nodiscard]] const double* data() const { return m_data; }
    [[nodiscard]] double* begin() { return m_data; }
    [[nodiscard]] double* end() { return m_data + m_size; }
    [[nodiscard]] const double* begin() const { return m_data; }
    [[nodiscard]] const double* end() const { return m_data + m_size; }
    double& operator[](size_type i) { return m_data[i]; }
    const double& operator[](size_type i) const { return m_data[i]; }

private:
    size_type m_size = 0;
    double m_data[inline_state_capacity]; // NOTE: left uninitialised: only [0, m_size) is ever read
};

/// Whether Op is one of odeint's linear combinations t1 = a1 t2 + a2 t3 + ...
/// (default_operations::scale_sum1 to scale_sum14, or derived from one, as the
/// generic Runge-Kutta stages are), which inline_state_algebra applies to two
/// elements at once.
namespace scale_sum_detection {
namespace ops = boost::numeric::odeint;
template <class... F>
std::true_type test(const ops::default_operations::scale_sum1<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum2<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum3<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum4<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum5<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum6<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum7<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum8<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum9<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum10<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum11<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum12<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum13<F...>*);
template <class... F>
std::true_type test(const ops::default_operations::scale_sum14<F...>*);
std::false_type test(...);
} // namespace scale_sum_detection

template <class Op>
inline constexpr bool is_scale_sum = decltype(scale_sum_detection::test(static_cast<const Op*>(nullptr)))::value;

/// odeint's algebra for inline_state: odeint's range_algebra with index loops.
///
/// Contract: for_eachN applies op to the i-th elements of the N states for i = 0,
/// 1, ... size() - 1 of the first, exactly as range_algebra does, and norm_inf is
/// range_algebra's: max(init, |x_i|) in index order from 0. So every result is bit
/// for bit range_algebra's over a std::vector with the same elements.
/// NOTE: a scale_sum runs on pairs of elements (SSE2 lanes, baseline x86-64):
/// each lane does the scalar code's multiplications and additions in the same
/// order, so the pair gives the two scalar results bit for bit. GCC leaves the
/// long combinations of rkf78 scalar (too many run-time alias checks).
struct inline_state_algebra {
    template <class... Args>
    static void for_each1(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each2(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each3(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each4(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each5(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each6(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each7(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each8(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each9(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each10(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each11(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each12(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each13(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each14(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }
    template <class... Args>
    static void for_each15(Args&&... args) { apply_last(std::forward_as_tuple(args...)); }

    static double norm_inf(const inline_state& s)
    {
        using std::abs;
        using std::max;
        double init = 0.0;
        for (std::size_t i = 0; i < s.size(); ++i) init = max(init, abs(s[i]));
        return init;
    }

private:
    /// The last tuple element is the operation, the others the states.
    template <class Tuple>
    static void apply_last(Tuple&& args)
    {
        constexpr std::size_t n_states = std::tuple_size_v<std::remove_reference_t<Tuple>> - 1;
        apply_states(std::get<n_states>(args), args, std::make_index_sequence<n_states>{});
    }

    template <class Op, class Tuple, std::size_t... I>
    static void apply_states(Op& op, Tuple& args, std::index_sequence<I...>)
    {
        const std::size_t n = std::get<0>(args).size();
        auto pointers = std::make_tuple(std::get<I>(args).data()...);
        std::size_t i = 0;
        if constexpr (is_scale_sum<std::remove_cv_t<Op>>) {
            for (; i + 2 <= n; i += 2) {
                std::tuple lanes{load_pair(std::get<I>(pointers) + i, I == 0)...};
                op(std::get<I>(lanes)...);
                std::memcpy(std::get<0>(pointers) + i, &std::get<0>(lanes), sizeof(pair_of_doubles));
            }
        }
        for (; i < n; ++i) op(std::get<I>(pointers)[i]...);
    }

    using pair_of_doubles = double __attribute__((vector_size(16)));

    /// Elements p[0] and p[1], or zeros for the output (which is only written).
    static pair_of_doubles load_pair(const double* p, bool output)
    {
        pair_of_doubles pair{};
        if (!output) std::memcpy(&pair, p, sizeof(pair));
        return pair;
    }
};

} // namespace ocpaudit::detail

namespace boost::numeric::odeint {
template <>
struct is_resizeable<ocpaudit::detail::inline_state> : boost::true_type {};
} // namespace boost::numeric::odeint
