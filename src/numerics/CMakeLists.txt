# numerics: small vectors and matrices (glm, doubles), our LU and LDL^T, the SVD, Result.
marionette_add_layer(numerics
  linalg.cpp
  math.cpp
  svd.cpp
)
