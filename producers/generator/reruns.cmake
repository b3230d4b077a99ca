# The regenerations of the generator's committed references, as data:
# CMakeLists.txt here registers them; producers/skipped.cmake names them when
# OCPAUDIT_BUILD_PRODUCERS is off.

# Reproduction of every committed reference: regenerate into the build tree
# (fixture setup), then compare number by number with the committed file.
# NOTE: 1e-9 absolute. On this build the regenerated file is bit-identical; on
# another compiler or libm, rounding moves the Newton iterate within its noise
# floor: converged attempts from different scan seeds differ by up to 2e-11 in
# lambda(0), and rerunning with a 10x tighter step tolerance (1e-14) moves the
# node values by at most 1.3e-10 (costates of the rendezvous, |lambda| ~ 46).
# 1e-9 is above both, and far below every defect ocpaudit_corrupt introduces.
set(ocpaudit_reproduction_tolerance 1e-9)
# problem | nodes | committed file (under cases/) | further arguments (optional)
# NOTE: the hp files are the rendezvous extremal on meshes of equal intervals
# (--mesh K: K intervals of --nodes listed nodes each), as hp producers lay a
# phase out; --nodes counts an interval's nodes there.
set(ocpaudit_references
  "earth-mars-flyby|16|earth_mars_flyby/flyby_16.h5"
  "earth-mars-flyby|40|earth_mars_flyby/flyby_40.h5"
  "earth-mars-flyby|8|earth_mars_flyby/flyby_hp_10x8_lgl.h5|--mesh 10 --points lgl"
  "earth-mars-flyby|8|earth_mars_flyby/flyby_hp_10x8_lgr.h5|--mesh 10 --points lgr"
  "earth-mars-rendezvous|40|earth_mars_rendezvous/rendezvous_40.h5"
  "earth-mars-rendezvous|60|earth_mars_rendezvous/rendezvous_60.h5"
  "earth-mars-rendezvous|8|earth_mars_rendezvous/rendezvous_hp_10x8_lgl.h5|--mesh 10 --points lgl"
  "earth-mars-rendezvous|8|earth_mars_rendezvous/rendezvous_hp_10x8_lgr.h5|--mesh 10 --points lgr"
  "earth-mars-rendezvous|10|earth_mars_rendezvous/rendezvous_hp_15x10_lgl.h5|--mesh 15 --points lgl"
  "mars-earth-rendezvous|40|mars_earth_rendezvous/rendezvous_40.h5"
  "earth-mars-rendezvous-3d|20|earth_mars_rendezvous_3d/rendezvous_3d_20.h5"
  "earth-mars-rendezvous-3d|40|earth_mars_rendezvous_3d/rendezvous_3d_40.h5"
  "earth-mars-flyby-3d|20|earth_mars_flyby_3d/flyby_3d_20.h5"
  "earth-mars-flyby-3d|40|earth_mars_flyby_3d/flyby_3d_40.h5"
  "earth-mars-earth-rendezvous-3d|20|earth_mars_earth_rendezvous_3d/double_rendezvous_3d_20.h5"
  "earth-mars-earth-rendezvous-3d|40|earth_mars_earth_rendezvous_3d/double_rendezvous_3d_40.h5")

# The test tag of a committed file: earth_mars_flyby/flyby_16.h5 -> earth_mars_flyby.flyby_16.
function(ocpaudit_reference_tag out file)
  string(REPLACE "/" "." tag "${file}")
  string(REPLACE ".h5" "" tag "${tag}")
  set(${out} "${tag}" PARENT_SCOPE)
endfunction()
