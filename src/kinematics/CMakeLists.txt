# kinematics: the skeleton and its pose, forward kinematics, Jacobians, constraints, damped least
# squares and the other IK solvers, balance, end effectors.
marionette_add_layer(kinematics
  balance.cpp
  constraints.cpp
  dls.cpp
  end_effectors.cpp
  forward_kinematics.cpp
  mirror.cpp
  jacobian.cpp
  skeleton.cpp
  solvers/ccd.cpp
  solvers/dls_solver.cpp
  solvers/fabrik.cpp
  solvers/jacobian_method.cpp
  solvers/pinv.cpp
  solvers/point_moves.cpp
  solvers/sdls.cpp
  solvers/solver.cpp
  solvers/transpose.cpp
)
