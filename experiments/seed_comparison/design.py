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
DESIGNS = {
    "quick": ["grains_emps", "groups_seed_mass_matched", "groups_emps_mass_matched"],
    "full": list(CELLS),
}


def cell_of_config(config):
    """A config of this folder run as it is (e.g. size_ratio_10): a cell without factors."""
    return _cell(config, [], "", "")
