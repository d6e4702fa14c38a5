# coupling/: the time loops that combine solvers: free flight of the beam body with
# quasi-steady wings and the PD controller; the flexible revolving wing (shell + CFD).
add_library(flexfly_coupling
  src/blended_kinematics.cpp
  src/flight_aerodynamics.cpp
  src/flight_cfd.cpp
  src/flight_checkpoint.cpp
  src/free_flight.cpp
  src/free_flight_output.cpp
  src/free_trim.cpp
  src/fsi_checkpoint.cpp
  src/pitch_stability.cpp
  src/revolving_fsi.cpp
  src/revolving_fsi_output.cpp
  src/verify.cpp
  src/verify_fsi.cpp
  src/verify_freeflight.cpp
  src/wing_interface.cpp
  src/wingbeat.cpp)
target_include_directories(flexfly_coupling PUBLIC include)
target_link_libraries(flexfly_coupling PUBLIC flexfly_beam flexfly_model flexfly_quasisteady
  flexfly_cfd flexfly_shell flexfly_overset flexfly_fluid flexfly_io PRIVATE flexfly_options)

flexfly_add_test(NAME coupling_tests SOURCES tests/free_flight_test.cpp
  tests/wing_interface_test.cpp
  tests/pitch_stability_test.cpp
  LIBS flexfly_coupling LABELS unit)
# The flexible revolving wing's coupled runs on a small grid (a verify-labelled executable: the
# CFD is too heavy for the sanitizer build's unit tests).
flexfly_add_test(NAME coupling_fsi_tests SOURCES tests/revolving_fsi_test.cpp
  LIBS flexfly_coupling LABELS verify)
# The CFD free flight on coarse grids (verify-labelled, as the FSI runs above).
flexfly_add_test(NAME coupling_flight_cfd_tests SOURCES tests/flight_cfd_test.cpp
  LIBS flexfly_coupling LABELS verify)
# Check 6, quick variant (verify_coupling): 20 wingbeats, 40 steps each; the fsi and freeflight suites'
# quick rows.
flexfly_add_test(NAME coupling_verify_tests SOURCES tests/free_flight_verify_test.cpp
  tests/fsi_verify_test.cpp
  tests/freeflight_verify_test.cpp
  LIBS flexfly_coupling LABELS verify)
