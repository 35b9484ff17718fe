deal_ii_pickup_tests()
# The whole protocol with refinement at the surface takes several minutes.
if(TEST verification/homogeneous_fluid_refined.release)
  set_tests_properties(verification/homogeneous_fluid_refined.release
                       PROPERTIES TIMEOUT 1800)
endif()
