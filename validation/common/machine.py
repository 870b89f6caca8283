"""The machine line every report prints: host, CPU model, its widest vector instructions, logical
CPUs and the thread setting, detected rather than typed, so a rerun elsewhere says where it ran
(two virtual machines can report the same host and model with different vector units, and the
kernels' speed differs several times between them)."""
import os
import platform


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def vector_isa():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    flags = set(line.split(":", 1)[1].split())
                    for name, flag in (("AVX-512", "avx512f"), ("AVX2", "avx2"), ("AVX", "avx")):
                        if flag in flags:
                            return name
                    return "SSE"
    except OSError:
        pass
    return platform.machine()


def describe(threads=None):
    """'host (CPU, vector ISA, N logical CPUs; T threads)': T from the argument, else OMP_NUM_THREADS, else
    'all CPUs' (OpenMP's default)."""
    if threads is None:
        threads = os.environ.get("OMP_NUM_THREADS")
    thread_text = f"{threads} threads" if threads else "threads: all CPUs"
    return (f"{platform.node()} ({cpu_model()}, {vector_isa()}, {os.cpu_count()} logical CPUs; "
            f"{thread_text})")
