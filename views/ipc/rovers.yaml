# Views of IPC rovers (propositional, typed; ../../../shared/benchmarks/rovers/
# domain.pddl): which rover gathers and sends which data first, then where the
# rovers drive and what they see, last the stores and camera calibration.
groups:
  science:    [communicated_soil_data, communicated_rock_data, communicated_image_data,
               have_soil_analysis, have_rock_analysis, have_image,
               at_soil_sample, at_rock_sample]
  equipment:  [equipped_for_soil_analysis, equipped_for_rock_analysis, equipped_for_imaging,
               on_board, supports, calibration_target, store_of]
  navigation: [at, can_traverse, visible, visible_from, at_lander, available, channel_free]
  resources:  [empty, full, calibrated]
views:
  - [science, equipment]
  - [science, equipment, navigation]
  - [science, equipment, navigation, resources]
