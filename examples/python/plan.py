#!/usr/bin/env python3
"""Example: plan a scenario through the optiwb C API from Python, standard library only (ctypes).

    python3 plan.py path/to/liboptiwb.so SCENARIO.json

Prints the status, the smoothed cost, and the first and last samples of the smoothed trajectory.
Exit codes: 0 a plan (optimal or ddp_only), 1 no plan, 2 a failed call.
"""
import ctypes
import sys

OWB_STATUS_OK = 0
OWB_STATUS_NOT_AVAILABLE = -14
OWB_TRAJECTORY_SMOOTHED = 1
OWB_QUANTITY_TIME, OWB_QUANTITY_POSITION = 0, 1
OWB_COST_SMOOTHED = 2
OWB_ABI_VERSION = 1

PROGRESS = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_double, ctypes.c_void_p)


class Options(ctypes.Structure):  # owb_options
    _fields_ = [("struct_size", ctypes.c_size_t), ("threads", ctypes.c_int),
                ("time_limit_s", ctypes.c_double), ("progress", PROGRESS),
                ("user_data", ctypes.c_void_p)]


class Cost(ctypes.Structure):  # owb_cost
    _fields_ = [("total", ctypes.c_double), ("tv", ctypes.c_double), ("snv", ctypes.c_double)]


class OptiwbError(RuntimeError):
    pass


def load(path):
    lib = ctypes.CDLL(path)
    P = ctypes.c_void_p
    size_p = ctypes.POINTER(ctypes.c_size_t)
    sigs = {
        "owb_abi_version": ([], ctypes.c_int),
        "owb_last_error": ([], ctypes.c_char_p),
        "owb_status_string": ([ctypes.c_int], ctypes.c_char_p),
        "owb_plan_status_string": ([ctypes.c_int], ctypes.c_char_p),
        "owb_problem_create_from_file": ([ctypes.c_char_p, ctypes.POINTER(P)], ctypes.c_int),
        "owb_problem_destroy": ([P], None),
        "owb_options_init": ([ctypes.POINTER(Options), ctypes.c_size_t], ctypes.c_int),
        "owb_solve": ([P, ctypes.POINTER(Options), ctypes.POINTER(P)], ctypes.c_int),
        "owb_result_destroy": ([P], None),
        "owb_result_status": ([P, ctypes.POINTER(ctypes.c_int)], ctypes.c_int),
        "owb_result_cost": ([P, ctypes.c_int, ctypes.POINTER(Cost)], ctypes.c_int),
        "owb_result_trajectory_size": ([P, ctypes.c_int, size_p, size_p], ctypes.c_int),
        "owb_result_trajectory": ([P, ctypes.c_int, ctypes.c_int,
                                   ctypes.POINTER(ctypes.c_double), ctypes.c_size_t, size_p],
                                  ctypes.c_int),
        "owb_result_joint_name": ([P, ctypes.c_int, ctypes.c_size_t, ctypes.c_char_p,
                                   ctypes.c_size_t, size_p], ctypes.c_int),
    }
    for name, (args, res) in sigs.items():
        f = getattr(lib, name)
        f.argtypes, f.restype = args, res
    if lib.owb_abi_version() != OWB_ABI_VERSION:
        raise OptiwbError(f"liboptiwb ABI {lib.owb_abi_version()}, this script {OWB_ABI_VERSION}")
    return lib


def check(lib, status, call):
    if status != OWB_STATUS_OK:
        raise OptiwbError(f"{call}: {lib.owb_status_string(status).decode()}: "
                          f"{lib.owb_last_error().decode()}")


def main():
    lib = load(sys.argv[1])
    problem, result = ctypes.c_void_p(), ctypes.c_void_p()
    check(lib, lib.owb_problem_create_from_file(sys.argv[2].encode(), ctypes.byref(problem)),
          "owb_problem_create_from_file")
    try:
        options = Options()
        check(lib, lib.owb_options_init(ctypes.byref(options), ctypes.sizeof(options)),
              "owb_options_init")
        options.threads = 1
        fractions = []

        def progress(fraction, _user_data):
            fractions.append(fraction)
            return 1  # nonzero: continue

        options.progress = PROGRESS(progress)  # kept alive by options until the solve returns
        check(lib, lib.owb_solve(problem, ctypes.byref(options), ctypes.byref(result)), "owb_solve")
        status = ctypes.c_int()
        check(lib, lib.owb_result_status(result, ctypes.byref(status)), "owb_result_status")
        print("status", lib.owb_plan_status_string(status.value).decode(),
              f"({len(fractions)} progress calls, last {fractions[-1]:g})")
        samples, joints = ctypes.c_size_t(), ctypes.c_size_t()
        s = lib.owb_result_trajectory_size(result, OWB_TRAJECTORY_SMOOTHED, ctypes.byref(samples),
                                           ctypes.byref(joints))
        if s == OWB_STATUS_NOT_AVAILABLE:
            print("no trajectory")
            return 1
        check(lib, s, "owb_result_trajectory_size")
        n, m = samples.value, joints.value
        t = (ctypes.c_double * n)()
        q = (ctypes.c_double * (n * m))()
        check(lib, lib.owb_result_trajectory(result, OWB_TRAJECTORY_SMOOTHED, OWB_QUANTITY_TIME, t,
                                             n, None), "owb_result_trajectory")
        check(lib, lib.owb_result_trajectory(result, OWB_TRAJECTORY_SMOOTHED,
                                             OWB_QUANTITY_POSITION, q, n * m, None),
              "owb_result_trajectory")
        names = []
        for j in range(m):
            length = ctypes.c_size_t()
            check(lib, lib.owb_result_joint_name(result, OWB_TRAJECTORY_SMOOTHED, j, None, 0,
                                                 ctypes.byref(length)), "owb_result_joint_name")
            buf = ctypes.create_string_buffer(length.value + 1)
            check(lib, lib.owb_result_joint_name(result, OWB_TRAJECTORY_SMOOTHED, j, buf,
                                                 len(buf), None), "owb_result_joint_name")
            names.append(buf.value.decode())
        cost = Cost()
        check(lib, lib.owb_result_cost(result, OWB_COST_SMOOTHED, ctypes.byref(cost)),
              "owb_result_cost")
        print(f"cost {cost.total:.6f} (tv {cost.tv:.6f}, snv {cost.snv:.6f}), {n} samples")
        for k in (0, n - 1):
            row = ", ".join(f"{name} {q[k * m + j]:.4f}" for j, name in enumerate(names))
            print(f"t {t[k]:.3f}: {row}")
        return 0
    except OptiwbError as e:
        print(e, file=sys.stderr)
        return 2
    finally:
        lib.owb_result_destroy(result)
        lib.owb_problem_destroy(problem)


if __name__ == "__main__":
    sys.exit(main())
