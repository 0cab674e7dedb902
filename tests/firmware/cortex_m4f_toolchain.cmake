# CMake toolchain file for a Cortex-M4F with hardware single-precision float (Debian's
# gcc-arm-none-eabi). Use: cmake -DCMAKE_TOOLCHAIN_FILE=tests/firmware/cortex_m4f_toolchain.cmake ...
# The flags are those of the firmware check (tests/firmware/CMakeLists.txt) minus its diagnostics.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
# No start files or linker script here: CMake's compiler checks build a library, not a program.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
# EIGEN_NO_MALLOC turns any heap use inside Eigen into an assertion; Eigen has no M4F vector path.
set(CMAKE_CXX_FLAGS_INIT
    "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -fno-exceptions -fno-rtti -DEIGEN_NO_MALLOC -DEIGEN_DONT_VECTORIZE")
# Build-machine programs (the generator) and packages (Eigen's headers, the flightsim package) come
# from the host; a sysroot would hold only target libraries.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
