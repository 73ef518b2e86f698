/* optiwb.h: the C API of the optiwb planner (C99). Optimal whole-body trajectories for a mobile
 * manipulator: load a scenario (optiwb-scenario/1), solve, read the result (optiwb-result/1).
 *
 * Conventions (docs/capi.md has the full reference):
 * - Every function that can fail returns an owb_status: OWB_STATUS_OK (0) when the call did its
 *   job, a negative code otherwise (-10.. bad arguments or input, -100.. internal). How a solve
 *   ended (optimal, infeasible, ...) is a separate value, the owb_plan_status of the result.
 * - On failure, owb_last_error() returns a message for the calling thread; every status-returning
 *   call sets it (to "" on success).
 * - Handles are opaque. Functions that create a handle write it to *out, and NULL on failure;
 *   owb_*_destroy(NULL) does nothing.
 * - Arrays and strings are copied into caller memory. Each copy function takes the buffer, its
 *   capacity (elements; for strings bytes including the terminating NUL) and a pointer that
 *   receives the needed count (for strings the length without the NUL). Pass buffer = NULL and
 *   capacity = 0 to query the size; a buffer that is too small gives
 *   OWB_STATUS_BUFFER_TOO_SMALL, the needed count, and leaves the buffer untouched.
 * - Structs that may grow carry struct_size: set it to sizeof(the struct) (owb_options_init does
 *   it for the options).
 * - No C++ exception ever leaves the library.
 * - Thread safety: a problem is immutable after creation and can be solved from several threads at
 *   once; a result is immutable and can be read from several threads at once. Destroying a handle
 *   while another thread uses it is the caller's error.
 */
#ifndef OPTIWB_H
#define OPTIWB_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#if defined(OWB_BUILDING_LIBRARY)
#define OWB_API __declspec(dllexport)
#else
#define OWB_API __declspec(dllimport)
#endif
#elif defined(__GNUC__)
#define OWB_API __attribute__((visibility("default")))
#else
#define OWB_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/** The ABI this header describes; compare with owb_abi_version() at run time. */
#define OWB_ABI_VERSION 1

/* ---- Call status ---------------------------------------------------------------------------- */

/** Did the call work. Negative values are errors, grouped in bands. */
typedef enum owb_status {
  OWB_STATUS_OK = 0,                 /**< the call did its job */
  OWB_STATUS_NULL_ARGUMENT = -10,    /**< a required pointer argument is NULL */
  OWB_STATUS_INVALID_ARGUMENT = -11, /**< an argument is out of range (enum, index, option) */
  OWB_STATUS_STRUCT_SIZE = -12,      /**< struct_size is not one this library knows */
  OWB_STATUS_BUFFER_TOO_SMALL = -13, /**< capacity below the needed count (which is returned) */
  OWB_STATUS_NOT_AVAILABLE = -14,    /**< the result has no such data (e.g. no DDP trajectory) */
  OWB_STATUS_INVALID_INPUT = -20,    /**< the scenario cannot be read or breaks a rule */
  OWB_STATUS_IO_ERROR = -21,         /**< a file cannot be written */
  OWB_STATUS_OUT_OF_MEMORY = -100,   /**< an allocation failed */
  OWB_STATUS_INTERNAL_ERROR = -101   /**< a bug: the message says where */
} owb_status;

/** A static English name of a call status ("ok", "null argument", ...); never NULL. */
OWB_API const char* owb_status_string(int status);

/** The last error message of the calling thread ("" after a successful call); never NULL.
 *  Valid until the thread's next optiwb call. */
OWB_API const char* owb_last_error(void);

/** The ABI version of the loaded library (OWB_ABI_VERSION of the header it was built from). */
OWB_API int owb_abi_version(void);

/** The library version, e.g. "0.1.0"; static, never NULL. */
OWB_API const char* owb_version_string(void);

/* ---- How a solve ended ---------------------------------------------------------------------- */

/** The outcome of a solve (files.md `status`). */
typedef enum owb_plan_status {
  OWB_PLAN_OPTIMAL = 0,      /**< DDP plan and a smoothed trajectory that passed the checker */
  OWB_PLAN_DDP_ONLY = 1,     /**< DDP plan; the smoothed trajectory is it, linearly interpolated */
  OWB_PLAN_INFEASIBLE = 2,   /**< no trajectory meets the constraints on the lattice */
  OWB_PLAN_TIME_LIMIT = 3,   /**< stopped at the time limit */
  OWB_PLAN_CANCELLED = 4,    /**< the progress callback returned 0 */
  OWB_PLAN_INVALID_INPUT = 5 /**< the problem cannot be planned as set (e.g. memory budget) */
} owb_plan_status;

/** The files.md name of a plan status ("optimal", "ddp_only", ...), "unknown" otherwise. */
OWB_API const char* owb_plan_status_string(int plan_status);

/* ---- Problem -------------------------------------------------------------------------------- */

/** A scenario, read and validated; immutable. */
typedef struct owb_problem owb_problem;

/** Reads the scenario file at path (relative mesh and map files are resolved against its
 *  folder). OWB_STATUS_INVALID_INPUT with the JSON path and the rule in owb_last_error(). */
OWB_API int owb_problem_create_from_file(const char* path, owb_problem** out);

/** Reads a scenario from NUL-terminated JSON text; relative file names are resolved against
 *  base_dir (NULL or "": the current directory). */
OWB_API int owb_problem_create_from_json(const char* json, const char* base_dir, owb_problem** out);

/** Frees a problem; NULL does nothing. */
OWB_API void owb_problem_destroy(owb_problem* problem);

/** The scenario name (copy protocol of the header comment). */
OWB_API int owb_problem_name(const owb_problem* problem, char* buffer, size_t capacity,
                             size_t* length);

/** The number of task waypoints. */
OWB_API int owb_problem_waypoint_count(const owb_problem* problem, size_t* count);

/* ---- Options and solve ---------------------------------------------------------------------- */

/** Progress callback: fraction of the work done in [0, 1], non-decreasing; called at least once
 *  per DP layer and per smoothing iteration, on the thread that called owb_solve. Return nonzero
 *  to continue, 0 to cancel (the result then has OWB_PLAN_CANCELLED). The last call of a solve
 *  has fraction 1 (its return value is then ignored). */
typedef int (*owb_progress_fn)(double fraction, void* user_data);

/** Options of a solve. Initialise with owb_options_init, then change fields. */
typedef struct owb_options {
  size_t struct_size;       /**< sizeof(owb_options); set by owb_options_init */
  int threads;              /**< worker threads; -1: the scenario's planner.threads; 0: all cores */
  double time_limit_s;      /**< s, wall clock; < 0: the scenario's planner.time_limit_s; 0: none */
  owb_progress_fn progress; /**< may be NULL */
  void* user_data;          /**< passed to progress unchanged */
} owb_options;

/** Sets every field to its default (threads -1, time_limit_s -1, no callback) and struct_size to
 *  the given size, which must be sizeof(owb_options) of the caller's header. */
OWB_API int owb_options_init(owb_options* options, size_t struct_size);

/** A solved plan; immutable. */
typedef struct owb_result owb_result;

/** Plans the problem. options may be NULL (defaults). OWB_STATUS_OK when the solve ran to an
 *  outcome, whatever it is (read it with owb_result_status); *out is then a new result to free
 *  with owb_result_destroy. Blocks until done. */
OWB_API int owb_solve(const owb_problem* problem, const owb_options* options, owb_result** out);

/** Frees a result; NULL does nothing. */
OWB_API void owb_result_destroy(owb_result* result);

/* ---- Result: status, costs, statistics ----------------------------------------------------- */

/** How the solve ended (an owb_plan_status). */
OWB_API int owb_result_status(const owb_result* result, int* plan_status);

/** Which cost (problem.md §5). */
typedef enum owb_cost_kind {
  OWB_COST_DDP = 0,            /**< the DDP plan, rectangle rule (the DP objective) */
  OWB_COST_DDP_CONTINUOUS = 1, /**< the DDP plan linearly interpolated, Gauss-Legendre */
  OWB_COST_SMOOTHED = 2        /**< the smoothed trajectory, continuous */
} owb_cost_kind;

/** A cost: total = sigma * tv + (1 - sigma) * snv. */
typedef struct owb_cost {
  double total; /**< the weighted sum */
  double tv;    /**< target visibility term I_TV, s */
  double snv;   /**< squared normalised joint velocity term I_SNV */
} owb_cost;

/** One cost of the result; OWB_STATUS_NOT_AVAILABLE when that trajectory is absent. */
OWB_API int owb_result_cost(const owb_result* result, int cost_kind, owb_cost* cost);

/** Counters and times of a solve. */
typedef struct owb_stats {
  size_t struct_size;         /**< set by the caller to sizeof(owb_stats) */
  int threads;                /**< worker threads used */
  double time_total_s;        /**< s, wall clock, whole solve */
  double time_ik_s;           /**< s, lattice and IK tables */
  double time_feasibility_s;  /**< s, node constraints */
  double time_relaxation_s;   /**< s, DP over layers and backtrack */
  double time_smoothing_s;    /**< s, the Ipopt stage */
  double time_check_s;        /**< s, the independent checker */
  int64_t nodes;              /**< feasible nodes over all layers */
  int64_t transitions;        /**< (source, target) pairs evaluated by the relaxation */
  int64_t narrow_phase_calls; /**< collision narrow-phase calls */
  int solver_iterations;      /**< Ipopt iterations (0 when smoothing did not run) */
} owb_stats;

OWB_API int owb_result_stats(const owb_result* result, owb_stats* stats);

/* ---- Result: trajectories ------------------------------------------------------------------- */

typedef enum owb_trajectory_kind {
  OWB_TRAJECTORY_DDP = 0,     /**< one sample per waypoint; positions only */
  OWB_TRAJECTORY_SMOOTHED = 1 /**< sampled at planner.output_rate_hz; with derivatives */
} owb_trajectory_kind;

typedef enum owb_quantity {
  OWB_QUANTITY_TIME = 0,        /**< t, s; samples values */
  OWB_QUANTITY_POSITION = 1,    /**< q, samples x joints, row-major (m / rad) */
  OWB_QUANTITY_VELOCITY = 2,    /**< qd, samples x joints (smoothed only) */
  OWB_QUANTITY_ACCELERATION = 3 /**< qdd, samples x joints (smoothed only) */
} owb_quantity;

/** Samples and joints of a trajectory (joints: 10, base x, y, heading then a1..a7);
 *  OWB_STATUS_NOT_AVAILABLE when the result has no such trajectory. */
OWB_API int owb_result_trajectory_size(const owb_result* result, int trajectory_kind,
                                       size_t* samples, size_t* joints);

/** Copies one quantity of a trajectory into values (capacity in doubles); *count receives the
 *  needed count (samples, or samples x joints). */
OWB_API int owb_result_trajectory(const owb_result* result, int trajectory_kind, int quantity,
                                  double* values, size_t capacity, size_t* count);

/** The name of joint `joint` of a trajectory (e.g. "base_x", "a1"). */
OWB_API int owb_result_joint_name(const owb_result* result, int trajectory_kind, size_t joint,
                                  char* buffer, size_t capacity, size_t* length);

/** The IK branch of each waypoint of the DDP plan (0..7). */
OWB_API int owb_result_ik_branches(const owb_result* result, int* branches, size_t capacity,
                                   size_t* count);

/** Base motion of one interval of the DDP plan (files.md base_motion). */
typedef enum owb_base_motion {
  OWB_BASE_MOTION_START = 0, /**< waypoint 0 */
  OWB_BASE_MOTION_TRANSLATE = 1,
  OWB_BASE_MOTION_ROTATE = 2,
  OWB_BASE_MOTION_STAY = 3,
  OWB_BASE_MOTION_ARC = 4
} owb_base_motion;

/** The base motion (an owb_base_motion) into each waypoint of the DDP plan. */
OWB_API int owb_result_base_motions(const owb_result* result, int* motions, size_t capacity,
                                    size_t* count);

/* ---- Result: checker and diagnostics -------------------------------------------------------- */

typedef enum owb_check_verdict {
  OWB_CHECK_NOT_RUN = 0,
  OWB_CHECK_PASS = 1,
  OWB_CHECK_FAIL = 2
} owb_check_verdict;

/** The independent checker's verdict on the returned trajectory and its number of violations. */
OWB_API int owb_result_check(const owb_result* result, int* verdict, size_t* violation_count);

/** One constraint violation found by the checker (its texts: owb_result_text). */
typedef struct owb_violation {
  size_t struct_size; /**< set by the caller to sizeof(owb_violation) */
  double t;           /**< s */
  double value;       /**< the offending quantity */
  double limit;       /**< its limit */
} owb_violation;

OWB_API int owb_result_violation(const owb_result* result, size_t index, owb_violation* violation);

/** Why the DP found what it found. */
typedef struct owb_diagnostics {
  size_t struct_size;      /**< set by the caller to sizeof(owb_diagnostics) */
  size_t layer_count;      /**< layers with candidate counts (owb_result_layer) */
  int first_dead_waypoint; /**< first waypoint with no feasible or reachable node, or -1 */
  size_t note_count;       /**< notes (owb_result_text OWB_TEXT_NOTE) */
} owb_diagnostics;

OWB_API int owb_result_diagnostics(const owb_result* result, owb_diagnostics* diagnostics);

/** Candidate counts of one waypoint: each rejected candidate under the first constraint it
 *  fails (problem.md §4). */
typedef struct owb_layer_diagnostics {
  size_t struct_size; /**< set by the caller to sizeof(owb_layer_diagnostics) */
  int waypoint;
  int64_t candidates;
  int64_t no_ik;
  int64_t joint_limits;
  int64_t forbidden_area;
  int64_t self_collision;
  int64_t environment_collision;
  int64_t shadow;
  int64_t feasible;
  int64_t reachable; /**< feasible nodes with an admissible predecessor chain */
} owb_layer_diagnostics;

OWB_API int owb_result_layer(const owb_result* result, size_t index, owb_layer_diagnostics* layer);

/* ---- Result: texts and files ---------------------------------------------------------------- */

typedef enum owb_text {
  OWB_TEXT_SCENARIO = 0,             /**< scenario name */
  OWB_TEXT_MESSAGE = 1,              /**< why the status is what it is ("" when optimal) */
  OWB_TEXT_SOLVER_STATUS = 2,        /**< Ipopt's return status name, or "disabled" */
  OWB_TEXT_SOLVER_MESSAGE = 3,       /**< the smoothing stage's message */
  OWB_TEXT_DEAD_REASON = 4,          /**< why first_dead_waypoint is dead, or "" */
  OWB_TEXT_NOTE = 5,                 /**< note `index` of the diagnostics */
  OWB_TEXT_VIOLATION_CONSTRAINT = 6, /**< constraint of violation `index`, e.g. "joint_velocity" */
  OWB_TEXT_VIOLATION_DETAIL = 7      /**< which joint / body / obstacle of violation `index` */
} owb_text;

/** A text of the result; index is used by the indexed texts and must be 0 otherwise. */
OWB_API int owb_result_text(const owb_result* result, int text, size_t index, char* buffer,
                            size_t capacity, size_t* length);

/** The whole result as optiwb-result/1 JSON text. */
OWB_API int owb_result_json(const owb_result* result, char* buffer, size_t capacity,
                            size_t* length);

/** Writes the result file (optiwb-result/1 JSON) at path. */
OWB_API int owb_result_write_json(const owb_result* result, const char* path);

/** Writes a trajectory as CSV: "t,<joints>" (+ qd_, qdd_ columns for the smoothed one). */
OWB_API int owb_result_write_csv(const owb_result* result, int trajectory_kind, const char* path);

#ifdef __cplusplus
}
#endif

#endif /* OPTIWB_H */
