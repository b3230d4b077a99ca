# The reruns of the optimizer's committed files and its usage-error tests, as data:
# CMakeLists.txt here registers them; producers/skipped.cmake names them when
# OCPAUDIT_BUILD_PRODUCERS is off.

# Reproduction of the committed ps_* files: rerun the optimizer into the build
# tree (fixture setup), then compare number by number (times, states, controls,
# costates, hamiltonian) with the committed file.
# NOTE: 1e-5 absolute. On this build every rerun is bit-identical (difference 0) but
# the 40-node minimum beta, made before results were put on one branch (2e99d09),
# which moved by 1.4e-12.
# IPOPT stops at its tolerance, not at a unique point: rerun with tol 1e-11
# instead of 1e-10 (a far larger perturbation of the iteration path than another
# machine's rounding), the files moved by 1.1e-10 (flyby 16), 5.1e-10 (flyby 40),
# 9.7e-7 (rendezvous 16), 6.9e-10 (rendezvous 40), 9.6e-10 (double rendezvous),
# 1.2e-5 (stay) and 1.3e-5 (elliptic rendezvous: costates of the closure), 6.8e-10
# (elliptic flyby). 1e-5 sits far below the distance of a degraded solution (a
# local optimum of the rendezvous is 1e-2 away, costates without closure 1e-1 to
# 1e4). The free-knot run ps_rendezvous_2x30 is NOT rerun: with tol 1e-11 it
# lands on another local optimum (8.2685 TU instead of 6.9959, a collapsed first
# segment), so a rerun would test IPOPT's path, not the optimizer; its committed
# file is still gated by its case verdict. The p-refined cycler on switch knots with
# its primer bracket is rerun (slow), bit-identical on this build; NOTE: it is
# path-sensitive: under tol 1e-11 its bracket solve ends at IPOPT's acceptable level
# (69 iterations) and is not kept, so the run falls back to the unbracketed mesh
# (producers/optimizer/README.md, "Not done").
# NOTE: the rate-limited rendezvous (ps_rendezvous_rate_3x30) is bit-identical on
# this build, but rerun with tol 1e-11 it moves by 5.3e-4 (costates) and 2.6e-4
# (controls) at the same optimum (tf 2e-10 TU apart, the same verdict): its singular
# arcs leave the controls and multipliers weakly determined (H does not depend on the
# rate there). Another machine's rounding may move it past 1e-5; the tolerance stays.
set(ocpaudit_optimizer_tolerance 1e-5)
# problem | optimizer options | committed file | timeout (s) | labels (comma-separated)
# NOTE: the minimum-beta bisection (64 solves, ~4 min), the root on the knotted
# mesh (TOMS 748, 6 mesh solves, ~2.5 min) and the p-refined cycler (~2 min) are
# `slow`: out of the default test command (ctest -LE slow); run them with ctest -L slow.
# NOTE: every other run takes under 3 s on this machine but the refined 10-phase
# double rendezvous (~16 s; README.md has the figures).
set(ocpaudit_optimizer_files
  "earth-mars-flyby|--nodes 16|earth_mars_flyby/ps_flyby_16.h5|60|optimizer"
  "earth-mars-flyby|--nodes 40|earth_mars_flyby/ps_flyby_40.h5|60|optimizer"
  "earth-mars-rendezvous|--nodes 16|earth_mars_rendezvous/ps_rendezvous_16.h5|60|optimizer"
  "earth-mars-rendezvous|--nodes 40|earth_mars_rendezvous/ps_rendezvous_40.h5|60|optimizer"
  "earth-mars-rendezvous|--nodes 20 --segments 4 --knot-from-nodes 40 --fixed-knots|earth_mars_rendezvous/ps_rendezvous_mesh_4x20.h5|60|optimizer"
  "earth-mars-earth-rendezvous|--nodes 60|earth_mars_earth_rendezvous/ps_double_rendezvous_60.h5|120|optimizer"
  "earth-mars-earth-rendezvous|--nodes 20 --segments 5 --knot-from-nodes 60 --fixed-knots --refine-nodes 1e-6 --refine-passes 2|earth_mars_earth_rendezvous_segmented/ps_double_rendezvous_5x20_refined.h5|120|optimizer"
  "earth-mars-earth-stay|--nodes 60|earth_mars_earth_stay/ps_stay_60.h5|120|optimizer"
  "earth-mars-earth-stay|--nodes 20 --segments 4 --knot-from-nodes 40 --fixed-knots --refine-nodes 1e-6 --refine-passes 2|earth_mars_earth_stay_segmented/ps_stay_4x20_refined.h5|60|optimizer"
  "earth-mars-flyby-elliptic|--nodes 40|earth_mars_flyby_elliptic/ps_flyby_elliptic_40.h5|60|optimizer"
  "earth-mars-rendezvous-elliptic|--nodes 40|earth_mars_rendezvous_elliptic/ps_rendezvous_elliptic_40.h5|60|optimizer"
  "earth-mars-rendezvous-elliptic|--nodes 20 --segments 4 --knot-from-nodes 30 --fixed-knots --refine-nodes 1e-6 --refine-passes 2|earth_mars_rendezvous_elliptic/ps_rendezvous_elliptic_4x20.h5|60|optimizer"
  "earth-mars-earth-rendezvous-elliptic|--nodes 20 --segments 5 --knot-from-nodes 60 --fixed-knots --periodic-controls --refine-nodes 1e-6 --refine-passes 2|earth_mars_earth_rendezvous_elliptic/ps_double_rendezvous_elliptic_5x20_refined.h5|300|optimizer,slow"
  "earth-mars-rendezvous-rate|--nodes 30 --knot-from-nodes 40 --mesh 0.1225 0.3063|earth_mars_rendezvous_rate/ps_rendezvous_rate_3x30.h5|60|optimizer"
  "synodic-cycler|--nodes 30 --switch-knots 1 --fixed-knots --knot-from-nodes 40 --periodic-controls --refine-nodes 1e-4 --refine-passes 4 --refine-max-nodes 90 --primer-brackets 30 --primer-bracket-nodes 160|synodic_cycler/ps_cycler_primer_bracket.h5|600|optimizer,slow"
  "minimum-beta-cycler|--nodes 40 --periodic-controls|minimum_beta_cycler/ps_minimum_beta_40.h5|900|optimizer,slow"
  "minimum-beta-cycler|--nodes 20 --switch-knots 1 --fixed-knots --knot-from-nodes 60 --periodic-controls --wrap-knots --bracket-factor 4 --beta-range 0.295 0.305|minimum_beta_cycler_segmented/ps_minimum_beta_mesh.h5|900|optimizer,slow")

# Usage errors exit 2 (the tools' convention, core/command_line.hpp): an option
# that needs another, an unknown option, a value out of range.
set(ocpaudit_optimizer_usage_errors
  "synodic-cycler --switch-knots 1 --output u.h5"
  "synodic-cycler --alpha-dot-max 1 --output u.h5"
  "synodic-cycler --output u.h5 --frobnicate"
  "synodic-cycler --nodes 2 --output u.h5"
  "synodic-cycler --switch-knots 1 --fixed-knots --knot-from-nodes 40 --wrap-knots --output u.h5"
  "minimum-beta-cycler --beta-range 0.29 0.31 --output u.h5"
  "minimum-beta-cycler --beta-range 0.29 --output u.h5"
  "minimum-beta-cycler --fixed-knots --knot-from-nodes 40 --beta-range 0.31 0.29 --output u.h5"
  "synodic-cycler --bracket-min-width 1e-5 --output u.h5"
  "synodic-cycler --switch-knots 1 --fixed-knots --knot-from-nodes 40 --bracket-factor 4 --bracket-min-width 0 --output u.h5"
  "synodic-cycler --switch-knots 1 --fixed-knots --knot-from-nodes 40 --primer-bracket-nodes 20 --output u.h5"
  "synodic-cycler --switch-knots 1 --fixed-knots --knot-from-nodes 40 --primer-brackets 8 --primer-bracket-nodes 2 --output u.h5"
  "synodic-cycler --switch-knots 1 --fixed-knots --knot-from-nodes 40 --periodic-controls --wrap-knots --wrap-after-refinement --output u.h5"
  "synodic-cycler --switch-knots 1 --fixed-knots --knot-from-nodes 40 --periodic-controls --refine-nodes 1e-4 --wrap-piece-nodes 20 --output u.h5"
  "synodic-cycler --switch-knots 1 --fixed-knots --knot-from-nodes 40 --periodic-controls --refine-nodes 1e-4 --wrap-knots --wrap-after-refinement --wrap-piece-nodes 2 --output u.h5")
