# The suite's longest discovered tests and their wall seconds on the 2-core machine (CTest's own record
# does not keep names with spaces): `ctest -j` starts them first, so that a long test does not
# run alone at the end of a clean clone's first run. Included after the discovered tests (the
# scripts' costs are set beside their add_test).
foreach(entry
    "soil:implicit elements: a paved site against the layered reference=40"
    "soil:implicit elements: a stiff layer stepped implicitly follows the small step=60"
    "soil:border: the perfectly matched layer stays at rest once the waves have left=98"
    "soil:local time stepping: a stiff layer substepped follows the small step everywhere=80"
    "soil:coarsened mesh: a layered site's PPV as on the conforming mesh, and converged=78"
    "soil:transfer functions: an off-centre moving load on a damped half-space, by reciprocity=15"
    "soil:damping layer by layer: a lossier top layer damps the surface wave in between=74"
    "soil:box: the damped two-layer site, the hysteretic fit against the hysteretic reference=65"
    "soil:box: the damped two-layer site against the causal constant-Q reference=57"
    "soil:box: reciprocity across an open trench and a block, source and receiver swapped=56"
    "soil:box: reciprocity across a concrete wall and from a slab, its elements implicit=50"
    "soil:box: across a trench and a block, one order higher on the same cells within 2 %=50"
    "soil:transfer functions: an off-centre moving load on a layered site, by reciprocity=15"
    "soil:spectral elements, Lamb nu = 0.45 at the default resolution: RMS error at 5, 10, 20 m=43"
    "soil:box: the two-layer site against the layered reference, undamped, 2 to 16 m=35"
    "soil:transfer functions: an off-centre moving load beside an open trench, by reciprocity=35"
    "soil:transfer functions: the file keeps them, and what does not match is refused=6"
    "soil:border: the wave reflected back to the receivers, against a domain twice as large=20"
    "soil:topography: an embankment of the ground's material, the crest as flat ground=40"
    "soil:topography: reciprocity between the road and a slope or the ground beyond=50"
    "soil:dipping interface: between equal materials, the flat ground's response=50"
    "soil:dipping interface: reciprocity across it, source and receiver swapped=50"
    "soil:closed domain: trench, blocks, a stiff wall implicit and a dipping layer keep the energy=18")
  string(FIND "${entry}" "=" split REVERSE)
  string(SUBSTRING "${entry}" 0 ${split} name)
  math(EXPR from "${split} + 1")
  string(SUBSTRING "${entry}" ${from} -1 seconds)
  set_tests_properties("${name}" PROPERTIES COST ${seconds})
endforeach()
