// Firmware - the probe on the host: entry point and plain stdout (the M4 build starts in m4_startup.cpp
// and writes through semihosting).
#include <cstdio>

extern "C" void firmware_write(const char* text) { std::fputs(text, stdout); }
int run_probe();

int main() { return run_probe(); }
