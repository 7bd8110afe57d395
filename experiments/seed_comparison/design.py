# The factorial design of Toyota & Kobayashi's comparison (docs/method.md section 6), read by the run script: each cell
# is a config of this folder plus config overrides, and its three factors.
#
#   soil_model:    grains (30 EMPS grains of 2.5 cm) or groups (30 rigid groups of 19 fluid-size particles);
#   water_model:   seed (Toyota & Kobayashi's pairing: EMPS water for the grains, classic MPS water for the groups),
#                  emps (the grains' EMPS water for both), validated (the hydrostatic tank's best set: mixed source,
#                  corrected_minimum gradient, inverse-square Laplacian, p = 0 at the interface) and
#                  validated_particle (the same with p = 0 on the surface particles, the tank's second-best set);
#   group_density: mass_matched (3.50 g/cm3: a group of 19 has the mass of a 2.65 g/cm3 grain) or buoyancy_matched
#                  (3.17 g/cm3: a group displaces 4.75 cm2 and a grain 6.25 cm2, so this is the grain's submerged
#                  weight); empty for the grains.
#
# For the grains the seed's water is the EMPS water: grains_emps is the seed's grains cell and its emps cell.

VALIDATED_PARTICLE = ["policies.constraint=mixed", "policies.gradient=corrected_minimum"]
VALIDATED = VALIDATED_PARTICLE + ["policies.surface_pressure=interface"]
BUOYANCY_MATCHED = ["soil.density=3170"]


def _cell(config, sets, soil, water, density=""):
    return {"config": config, "sets": sets, "soil_model": soil, "water_model": water, "group_density": density}


CELLS = {
    "grains_emps": _cell("non_uniform", [], "grains", "emps"),
    "grains_validated": _cell("non_uniform", VALIDATED, "grains", "validated"),
    "grains_validated_particle": _cell("non_uniform", VALIDATED_PARTICLE, "grains", "validated_particle"),
}
for _density, _sets in (("mass_matched", []), ("buoyancy_matched", BUOYANCY_MATCHED)):
    CELLS["groups_seed_" + _density] = _cell("uniform_group", _sets, "groups", "seed", _density)
    CELLS["groups_emps_" + _density] = _cell("uniform_group_emps", _sets, "groups", "emps", _density)
    CELLS["groups_validated_" + _density] = _cell("uniform_group_emps", VALIDATED + _sets, "groups", "validated",
                                                 _density)
    CELLS["groups_validated_particle_" + _density] = _cell("uniform_group_emps", VALIDATED_PARTICLE + _sets, "groups",
                                                          "validated_particle", _density)

SEED_PAIR = ["grains_emps", "groups_seed_mass_matched"]  # Toyota & Kobayashi's two models
SAME_WATER_PAIR = ["grains_emps", "groups_emps_mass_matched"]  # the two soil models in the grains' water
QUICK = ["grains_emps", "groups_seed_mass_matched", "groups_emps_mass_matched"]

# Convergence of the seed's pair and the same-water pair. fine: l0 = 2.5 mm, the grains of 10 l0 and the groups of
# 73 members of 2.5 mm (rigid_group_offsets), mass matched at 2650 x 100 / 73 = 3630 kg/m3. half_dt: dt_max and the
# Courant number of each config halved.
FINE_L0 = ["particles.l0=0.0025"]
FINE_GROUPS = FINE_L0 + ["soil.member_diameter=0.0025", "soil.density=3630"]
HALF_DT = {"non_uniform": ["time.dt_max=5e-4", "time.courant=0.1"],
           "uniform_group": ["time.dt_max=1e-4", "time.courant=0.1"],
           "uniform_group_emps": ["time.dt_max=5e-4", "time.courant=0.1"]}


def _with(name, sets):
    return dict(CELLS[name], sets=CELLS[name]["sets"] + sets)


DESIGNS = {
    "quick": {name: CELLS[name] for name in QUICK},
    "full": dict(CELLS),
    "fine": {name: _with(name, FINE_L0 if name.startswith("grains") else FINE_GROUPS) for name in QUICK},
    "half_dt": {name: _with(name, HALF_DT[CELLS[name]["config"]]) for name in QUICK},
}
DEFAULT_ENSEMBLE = {"quick": 2, "full": 20, "fine": 3, "half_dt": 5}


def cell_of_config(config):
    """A config of this folder run as it is (e.g. size_ratio_10): a cell without factors."""
    return _cell(config, [], "", "")
