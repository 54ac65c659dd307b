# kinematics: the skeleton and its pose, forward kinematics, Jacobians, constraints, damped least
# squares and the other IK solvers, balance, end effectors.
marionette_add_layer(kinematics
  balance.cpp
  constraints.cpp
  dls.cpp
  dls_system.cpp
  end_effectors.cpp
  forward_kinematics.cpp
  mirror.cpp
  jacobian.cpp
  limit_locking.cpp
  pin_diagnosis.cpp
  skeleton.cpp
  solvers/ccd.cpp
  solvers/fabrik.cpp
  solvers/jacobian_method.cpp
  solvers/pinv.cpp
  solvers/point_moves.cpp
  solvers/sdls.cpp
  solvers/solver.cpp
  solvers/transpose.cpp
)
# the private headers (limit_locking.hpp, solvers/solver_internal.hpp) are this folder's; tests of
# the layer reach them through MARIONETTE_KINEMATICS_PRIVATE_DIR
set(MARIONETTE_KINEMATICS_PRIVATE_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
