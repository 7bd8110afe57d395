// The state of an MPS step that outlives a step: the reference values (kept in step with removed
// particles, written to and read from checkpoints), and the release of the per-step work memory
// before the final report (mps_step.hpp).
#include "methods/mps_step.hpp"

#include <type_traits>

namespace mpslab {

template <int D>
void MpsStep<D>::remove_particles(const std::vector<char>& removed) {
  auto keep = [&](auto& v) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!removed[i])
        v[out++] = v[i];
    v.resize(out);
  };
  keep(ref_.n0);
  keep(ref_.n0_lap);
  keep(ref_.lambda0);
  keep(ref_.N0);
  keep(ref_.V0);
  keep(ref_.V0_scaled);
  keep(a_hydro_);       // one per particle, handed to the soil integrator after the step
  list_origin_.clear(); // particle indices changed: search again at the next step
}

template <int D>
void MpsStep<D>::release_work_memory() {
  auto release = [](auto&... v) { ((std::remove_reference_t<decltype(v)>().swap(v)), ...); };
  release(list_.offset, list_.pairs, list_origin_, div_, lap_coefficient_, n_start_, u_start_,
          r_start_, lap_u_, grad_p_, a_explicit_, own_reference_, ppe_density_, wet_);
  list_.position = {};
  system_ = PpeSystem{};
}

template <int D>
void MpsStep<D>::save(StateWriter& out) const {
  out.put(ref_.l0);
  out.put(ref_.re_n);
  out.put(ref_.averaged_radius);
  for (const auto* v : {&ref_.n0, &ref_.n0_lap, &ref_.lambda0, &ref_.N0, &ref_.V0, &ref_.V0_scaled})
    out.put(*v);
}

template <int D>
void MpsStep<D>::load(StateReader& in) {
  in.get(ref_.l0);
  in.get(ref_.re_n);
  in.get(ref_.averaged_radius);
  for (auto* v : {&ref_.n0, &ref_.n0_lap, &ref_.lambda0, &ref_.N0, &ref_.V0, &ref_.V0_scaled})
    in.get(*v);
}

template class MpsStep<2>;
template class MpsStep<3>;

} // namespace mpslab
