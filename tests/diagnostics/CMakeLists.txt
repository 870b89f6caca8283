# Diagnostics: programs behind measurements quoted in docs/, built only on request.
add_executable(held_force_work EXCLUDE_FROM_ALL held_force_work.cpp)
target_link_libraries(held_force_work PRIVATE cloglb_test_support cloglb_warnings)
