// Firmware - the probe's output on the host: plain stdout (the M4 build writes through semihosting).
#include <cstdio>

extern "C" void firmware_write(const char* text) { std::fputs(text, stdout); }
