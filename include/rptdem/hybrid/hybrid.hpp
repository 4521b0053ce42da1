// rptdem/hybrid/hybrid.hpp: a closed set of contact laws used side by side (theory §4), e.g.
// the paper's LM + FJCM hybrid
//   using model = rptdem::hybrid<rptdem::linear_model<2>, rptdem::flat_joint_model<2, 2>>;
// Each contact carries a small model id (its law's position in the list); dispatch() turns
// the id into a compile-time index through an if-chain over the ids (which the compiler
// folds into compares or a jump table), so the hot loop has no vtable, no std::function and
// every law call can be inlined. The laws stay stateless; the host owns the state, either
//  (a) in per-law pools (one std::vector per law: SoA hosts, bucketed loops), addressed by a
//      contact_handle {model, index}, or
//  (b) as one tagged record per contact, hybrid::state (model id + bytes of the largest
//      law state), evaluated by the pure hybrid::evaluate() into a common result.
// Which law a pair gets is the job of the assignment policies (hybrid/assignment.hpp). The
// host contract (core/host_contract.hpp) is dispatched by model id like evaluate(); hybrid
// knows no particular law.
#pragma once

#include "rptdem/core/concepts.hpp"
#include "rptdem/core/energy.hpp"
#include "rptdem/core/events.hpp"
#include "rptdem/core/host_contract.hpp"
#include "rptdem/core/kinematics.hpp"
#include "rptdem/core/parameter_error.hpp"
#include "rptdem/core/vec.hpp"
#include "rptdem/hybrid/assignment.hpp"

#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace rptdem {

/// A law that can join a hybrid: a ContactLaw whose result also reports the moments on both
/// pieces and the energies (what a host sums whatever the law), with a default-constructible
/// state (so it can be copied out of the tagged record's bytes).
template <class L>
concept HybridMember =
    ContactLaw<L> && std::default_initializable<typename L::state> && SharedResult<L>;

/// Where a contact's state lives in hybrid<...>::pools: the law and the index in its pool.
struct contact_handle {
  model_id model = default_model_id;  ///< position of the law in the hybrid's list [-]
  std::uint32_t index = 0;       ///< index in that law's pool [-]
  friend constexpr bool operator==(const contact_handle&, const contact_handle&) = default;
};

template <class... Laws>
struct hybrid {
  using model_id = rptdem::model_id;
  static_assert(sizeof...(Laws) >= 1, "hybrid: needs at least one law");
  static_assert(sizeof...(Laws) <= std::size_t{std::numeric_limits<model_id>::max()} + 1,
                "hybrid: model ids are 8-bit, at most 256 laws");
  static_assert((HybridMember<Laws> && ...),
                "hybrid: every law must satisfy rptdem::HybridMember (a ContactLaw whose "
                "result has force, moment1, moment2, energy and events)");

  static constexpr std::size_t count = sizeof...(Laws);

  template <std::size_t I>
  using law = std::tuple_element_t<I, std::tuple<Laws...>>;
  template <std::size_t I>
  using law_state = typename law<I>::state;
  template <std::size_t I>
  using law_result = typename law<I>::result;
  template <std::size_t I>
  using index = std::integral_constant<std::size_t, I>;

  static constexpr int dim = law<0>::dim;
  static_assert(((Laws::dim == dim) && ...), "hybrid: all laws must share one Dim");
  using kinematics = contact_kinematics<dim>;

  /// One params per law, in the order of the list (per material pair, as for a single law).
  using params = std::tuple<typename Laws::params...>;

  /// Validates every law's params, first to last; the first failure's parameter_error
  /// propagates unchanged (it names the law's parameter, value and unit).
  static void validate(const params& p) {
    std::apply([](const auto&... q) { (q.validate(), ...); }, p);
  }

  static constexpr bool valid_id(model_id id) noexcept { return id < count; }

  /// Throws parameter_error naming 'model_id' unless id < count.
  static void check_id(model_id id) {
    if (!valid_id(id)) [[unlikely]] throw_bad_id(id);
  }

  /// Calls f(index<I>{}) for the I == id and returns its result. f must return the same
  /// type for every I. Throws parameter_error (name 'model_id') if id >= count; f is then
  /// not called.
  template <class F>
  static decltype(auto) dispatch(model_id id, F&& f) {
    static_assert(same_return<F&>(std::make_index_sequence<count>{}),
                  "hybrid::dispatch: f(index<I>) must return the same type for every law");
    check_id(id);
    return dispatch_from<0>(id, f);
  }

  /// Calls f(index<I>{}) for every I in order (setup code: validation, stiffness tables...).
  template <class F>
  static void for_each_law(F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) { (f(index<I>{}), ...); }(
        std::make_index_sequence<count>{});
  }

  // ---------------------------------------------------------------------------------------
  // The host contract by model id (every law must satisfy HostLaw to use these).

  /// The host contract of law I.
  template <std::size_t I>
  using contract = host_traits<law<I>>;

  /// Stiffness of a contact of law id for the critical time step (throws for a bad id).
  static step_stiffness stiffness(const params& p, model_id id, const kinematics& k) {
    return dispatch(id, [&](auto I) {
      constexpr std::size_t i = decltype(I)::value;
      return contract<i>::stiffness(std::get<i>(p), k);
    });
  }
  /// Whether contacts of law id may live beyond the neighbour list (false for a bad id).
  static constexpr bool outlives_neighbours(model_id id) noexcept {
    constexpr std::array<bool, count> t{host_traits<Laws>::outlives_neighbours...};
    return valid_id(id) && t[id];
  }
  /// Whether an open contact of law id with no history may be skipped (false for a bad id).
  static constexpr bool skips_when_open(model_id id) noexcept {
    constexpr std::array<bool, count> t{host_traits<Laws>::skips_when_open...};
    return valid_id(id) && t[id];
  }
  /// The gap beyond which an open contact of law id may be skipped [m] (throws for a bad id).
  static double open_gap(const params& p, model_id id) {
    return dispatch(id, [&](auto I) {
      constexpr std::size_t i = decltype(I)::value;
      return contract<i>::open_gap(std::get<i>(p));
    });
  }

  // ---------------------------------------------------------------------------------------
  // (b) One tagged record per contact.

  static constexpr std::size_t state_size = std::max({sizeof(typename Laws::state)...});
  static constexpr std::size_t state_align = std::max({alignof(typename Laws::state)...});

  /// The state of one contact of any law: its model id and the bytes of that law's state
  /// (trivially copyable, fixed size: a host may memcpy it, or keep an array of it).
  /// A default-constructed record holds zero bytes, not a law's state: fill it with
  /// initial(), make() or set().
  struct state {
    alignas(state_align) std::array<std::byte, state_size> bytes{};
    model_id model = default_model_id;  ///< which law the bytes belong to [-]

    template <std::size_t I>
    static state make(const law_state<I>& s) noexcept {
      state t;
      t.template set<I>(s);
      return t;
    }
    /// Replace the content by a state of law I (the model id follows).
    template <std::size_t I>
    void set(const law_state<I>& s) noexcept {
      static_assert(I < count);
      model = static_cast<model_id>(I);
      std::memcpy(bytes.data(), &s, sizeof(s));
    }
    /// The state of law I; throws parameter_error (name 'model_id') if model != I.
    template <std::size_t I>
    law_state<I> get() const {
      static_assert(I < count);
      if (model != I) [[unlikely]] throw_wrong_law(model, I);
      return get_unchecked<I>();
    }
    /// The state of law I in place, without a copy. Precondition: model == I.
    template <std::size_t I>
    const law_state<I>& view() const noexcept {
      // The bytes hold a law_state<I> written by set<I>(): C++20 implicitly creates that
      // (implicit-lifetime) object in the byte array, and launder gives a pointer to it.
      return *std::launder(reinterpret_cast<const law_state<I>*>(bytes.data()));
    }
    /// Precondition: model == I (e.g. inside dispatch(model, ...)).
    template <std::size_t I>
    law_state<I> get_unchecked() const noexcept {
      law_state<I> s;
      std::memcpy(&s, bytes.data(), sizeof(s));  // defined: the state is trivially copyable
      return s;
    }
  };
  static_assert(std::is_trivially_copyable_v<state>);

  /// What a host sums from any law each step.
  struct output {
    vec<dim> force = vec<dim>::Zero();        ///< contact force on piece 2 [N]
    angular<dim> moment1 = zero_spin<dim>();  ///< moment on piece 1 about its centre [N m]
    angular<dim> moment2 = zero_spin<dim>();  ///< moment on piece 2 about its centre [N m]
    contact_energy energy{};                  ///< this step's energies (see core/energy.hpp)
    contact_event events = contact_event::none;
  };
  /// The common result: the output and the state to commit. The law's own result (e.g. a
  /// flat joint's break records) stays reachable through the evaluate() overload taking a
  /// callback.
  struct result : output {
    state next{};  ///< state to commit (same model id)
  };

  /// The common output of law I's result.
  template <std::size_t I>
  static output output_of(index<I>, const law_result<I>& r) {
    output c;
    c.force = r.force;
    c.moment1 = r.moment1;
    c.moment2 = r.moment2;
    c.energy = r.energy;
    c.events = r.events;
    return c;
  }
  /// The common result of law I's result.
  template <std::size_t I>
  static result common(index<I> i, const law_result<I>& r) {
    result c;
    static_cast<output&>(c) = output_of(i, r);
    c.next.template set<I>(r.next);
    return c;
  }

  /// Initial state of a new contact of law id (throws for a bad id).
  static state initial(const params& p, model_id id, const kinematics& k) {
    return dispatch(id, [&](auto I) {
      constexpr std::size_t i = decltype(I)::value;
      return state::template make<i>(law<i>::initial(std::get<i>(p), k));
    });
  }
  /// Initial state of a contact created after genesis: the default law, model id 0
  /// (theory §4 step 3).
  static state initial(const params& p, const kinematics& k) {
    return initial(p, default_model_id, k);
  }

  /// Pure: the law of s.model evaluated on its state (throws for a bad id).
  static result evaluate(const params& p, const state& s, const kinematics& k) {
    return dispatch(s.model, [&](auto I) {
      constexpr std::size_t i = decltype(I)::value;
      return common(I, law<i>::evaluate(std::get<i>(p), s.template view<i>(), k));
    });
  }

  /// As evaluate(), and also calls on_law_result(index<I>{}, const law_result<I>&) with the
  /// law's own result before it is reduced to the common one.
  template <class OnLawResult>
  static result evaluate(const params& p, const state& s, const kinematics& k,
                         OnLawResult&& on_law_result) {
    return dispatch(s.model, [&](auto I) {
      constexpr std::size_t i = decltype(I)::value;
      const law_result<i> r = law<i>::evaluate(std::get<i>(p), s.template view<i>(), k);
      on_law_result(I, r);
      return common(I, r);
    });
  }

  /// As evaluate(), but writes the next state straight into `next` (which may be s itself)
  /// instead of returning it: one copy of the state less, for hosts that commit at once.
  static output evaluate_into(const params& p, const state& s, const kinematics& k,
                              state& next) {
    return dispatch(s.model, [&](auto I) {
      constexpr std::size_t i = decltype(I)::value;
      const law_result<i> r = law<i>::evaluate(std::get<i>(p), s.template view<i>(), k);
      next.template set<i>(r.next);
      return output_of(I, r);
    });
  }

  // ---------------------------------------------------------------------------------------
  // (a) Per-law pools for structure-of-arrays hosts.

  class pools {
   public:
    template <std::size_t I>
    std::vector<law_state<I>>& get() noexcept {
      return std::get<I>(v_);
    }
    template <std::size_t I>
    const std::vector<law_state<I>>& get() const noexcept {
      return std::get<I>(v_);
    }
    std::tuple<std::vector<typename Laws::state>...>& tuple() noexcept { return v_; }
    const std::tuple<std::vector<typename Laws::state>...>& tuple() const noexcept { return v_; }

    /// Number of contacts of law id (throws for a bad id).
    std::size_t size(model_id id) const {
      return dispatch(id, [&](auto I) { return std::get<decltype(I)::value>(v_).size(); });
    }
    /// Number of contacts of all laws.
    std::size_t size() const noexcept {
      return std::apply([](const auto&... v) { return (std::size_t{0} + ... + v.size()); }, v_);
    }
    void clear() noexcept {
      std::apply([](auto&... v) { (v.clear(), ...); }, v_);
    }

    /// Appends a state of law I; returns its handle.
    template <std::size_t I>
    contact_handle add(const law_state<I>& s) {
      auto& v = std::get<I>(v_);
      if (v.size() >= std::numeric_limits<std::uint32_t>::max()) [[unlikely]] {
        throw parameter_error("pool size", static_cast<double>(v.size()), "-",
                              "must stay below 2^32 - 1 contacts per law");
      }
      v.push_back(s);
      return {static_cast<model_id>(I), static_cast<std::uint32_t>(v.size() - 1)};
    }
    /// Appends the content of a tagged state to the pool of its law.
    contact_handle add(const state& s) {
      return dispatch(s.model, [&](auto I) {
        constexpr std::size_t i = decltype(I)::value;
        return add<i>(s.template view<i>());
      });
    }
    /// Appends the initial state of a new contact of law id (id 0 for post-genesis contacts).
    contact_handle create(const params& p, model_id id, const kinematics& k) {
      return dispatch(id, [&](auto I) {
        constexpr std::size_t i = decltype(I)::value;
        return add<i>(law<i>::initial(std::get<i>(p), k));
      });
    }

    /// The state behind a handle as a tagged record (throws for a bad handle).
    state tagged(contact_handle h) const {
      return dispatch(h.model, [&](auto I) {
        constexpr std::size_t i = decltype(I)::value;
        const auto& v = std::get<i>(v_);
        check_index(h, v.size());
        return state::template make<i>(v[h.index]);
      });
    }

    /// Removes a contact by moving the last state of its pool into its slot (O(1); indices
    /// of the other pools are untouched). Returns the former index of the state that moved,
    /// so the host can repoint that contact's handle to h.index; returns h.index itself when
    /// h was the last one (nothing moved). Throws for a bad handle.
    std::uint32_t remove(contact_handle h) {
      return dispatch(h.model, [&](auto I) {
        auto& v = std::get<decltype(I)::value>(v_);
        check_index(h, v.size());
        const auto last = static_cast<std::uint32_t>(v.size() - 1);
        if (h.index != last) v[h.index] = v[last];
        v.pop_back();
        return last;
      });
    }

   private:
    static void check_index(contact_handle h, std::size_t size) {
      if (h.index >= size) [[unlikely]] {
        throw parameter_error("handle.index", static_cast<double>(h.index), "-",
                              "must be < the size of the law's pool (" +
                                  std::to_string(size) + ")");
      }
    }
    std::tuple<std::vector<typename Laws::state>...> v_;
  };

  /// Bucketed path: every contact of pool I in one loop, one law, no id test inside, so the
  /// law inlines and the loop may vectorise. kin_of(n) returns the kinematics of contact n of
  /// pool I; sink(n, const law_result<I>&) receives its result. Pure apart from the sink,
  /// which may commit into s.get<I>()[n] (it must not add or remove contacts).
  template <std::size_t I, class KinOf, class Sink>
  static void evaluate_pool(const params& p, const pools& s, KinOf&& kin_of, Sink&& sink) {
    const auto& q = std::get<I>(p);
    const auto& v = s.template get<I>();
    const std::size_t n = v.size();
    for (std::size_t c = 0; c < n; ++c) {
      sink(c, law<I>::evaluate(q, v[c], kin_of(c)));
    }
  }

  /// evaluate_pool for every law in order: kin_of(contact_handle) gives the kinematics and
  /// sink(index<I>{}, contact_handle, const law_result<I>&) receives each result.
  template <class KinOf, class Sink>
  static void evaluate_pools(const params& p, const pools& s, KinOf&& kin_of, Sink&& sink) {
    for_each_law([&](auto I) {
      constexpr std::size_t i = decltype(I)::value;
      evaluate_pool<i>(
          p, s,
          [&](std::size_t c) -> decltype(auto) {
            return kin_of(contact_handle{static_cast<model_id>(i), static_cast<std::uint32_t>(c)});
          },
          [&](std::size_t c, const law_result<i>& r) {
            sink(I, contact_handle{static_cast<model_id>(i), static_cast<std::uint32_t>(c)}, r);
          });
    });
  }

 private:
  template <std::size_t I, class F>
  static decltype(auto) dispatch_from(model_id id, F& f) {
    if constexpr (I + 1 == count) {
      return f(index<I>{});  // id < count was checked, so id == I here
    } else {
      if (id == I) return f(index<I>{});
      return dispatch_from<I + 1>(id, f);
    }
  }

  template <class F, std::size_t... I>
  static constexpr bool same_return(std::index_sequence<I...>) {
    return (std::is_same_v<std::invoke_result_t<F, index<0>>, std::invoke_result_t<F, index<I>>> &&
            ...);
  }

  [[noreturn]] static void throw_bad_id(model_id id) {
    throw parameter_error("model_id", static_cast<double>(id), "-",
                          "must be < the number of laws (" + std::to_string(count) + ")");
  }
  [[noreturn]] static void throw_wrong_law(model_id id, std::size_t wanted) {
    throw parameter_error("model_id", static_cast<double>(id), "-",
                          "must equal the law requested (" + std::to_string(wanted) + ")");
  }
};

}  // namespace rptdem
