// Firmware - the smallest start-up for QEMU's mps2-an386 board (Cortex-M4F): vector table, FPU enable,
// .data/.bss set-up, the probe (run_probe), and ARM semihosting for text output and the exit status. No newlib
// syscalls are needed: the probe formats its own text.
#include <cstdint>

int run_probe();

extern "C" {
extern std::uint32_t _data_load, _data_start, _data_end, _bss_start, _bss_end, _stack_top;
void firmware_write(const char* text);
[[noreturn]] void reset_handler();
}

namespace {

// One semihosting call (BKPT 0xAB on M-profile): operation in r0, parameter block in r1.
int semihost(int operation, const void* parameter) {
  register int r0 asm("r0") = operation;
  register const void* r1 asm("r1") = parameter;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

constexpr int kSysWrite0 = 0x04;  // write a NUL-terminated string to the host console
constexpr int kSysExit = 0x20;    // end the emulation; parameter block {reason, status}
constexpr std::uint32_t kApplicationExit = 0x20026;

}  // namespace

extern "C" void firmware_write(const char* text) { semihost(kSysWrite0, text); }

extern "C" [[noreturn]] void reset_handler() {
  // CPACR: full access to CP10/CP11 (the FPU) before any float instruction runs.
  *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u) |= 0xFu << 20;
  asm volatile("dsb\n\tisb" ::: "memory");
  for (std::uint32_t *from = &_data_load, *to = &_data_start; to < &_data_end;) *to++ = *from++;
  for (std::uint32_t* to = &_bss_start; to < &_bss_end;) *to++ = 0;
  const std::uint32_t block[2] = {kApplicationExit, static_cast<std::uint32_t>(run_probe())};
  semihost(kSysExit, block);
  for (;;) {
  }
}

// Initial stack pointer and reset vector; the probe takes no interrupts, so nothing else is needed.
extern "C" __attribute__((section(".vectors"), used))
const void* const vector_table[2] = {&_stack_top, reinterpret_cast<const void*>(&reset_handler)};
