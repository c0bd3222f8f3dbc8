# cfd: the DLM/SIMPLE solver (paper §2-3). Issue 3 fills it; for now it only
# states what it is, so the executable and tests link the final layout.
add_library(bouncekit_cfd src/cfd.cpp)
target_include_directories(bouncekit_cfd PUBLIC include)
target_link_libraries(bouncekit_cfd PUBLIC bouncekit_core PRIVATE bouncekit_warnings Eigen3::Eigen)
