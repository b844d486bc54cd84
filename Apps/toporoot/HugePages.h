// Transparent huge pages for the CLI's large buffers.
#pragma once

namespace toporootcli
{

/// A 375x375x471 scan makes buffers of hundreds of MB. glibc maps each with
/// mmap and the kernel then faults it in 4 KiB page by page, which on a
/// virtual machine costs about a quarter of a simplification's time. glibc
/// (2.35 and later) can ask for 2 MiB transparent huge pages for its mappings,
/// but only through GLIBC_TUNABLES read at start-up, so this re-executes the
/// program once with glibc.malloc.hugetlb=1 added. It does nothing when the
/// tunable is already set, when TOPOROOT_HUGE_PAGES=0, when the kernel has
/// transparent huge pages off, when a launcher runs the program (valgrind,
/// ld.so: /proc/self/exe is then not this binary), or off glibc; if exec
/// fails the run goes on as is.
void restartWithHugePages(char** argv);

} // namespace toporootcli
