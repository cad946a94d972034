"""The checks behind the exercises, one module per lesson (`lesson02.q1`, ...).

Each `qN` is a `lessons.feedback.Check`. Called as `qN(answer, seed=0)` (otter's tests do this in
the student's kernel) it raises `Hint` with a message for the student, or returns quietly when
the answer is right; `make grade` uses its parts (`inputs`, `collect`, `verdict`) to run the
student's code in a sandbox and judge the results outside it. The public tests use seed 0, the
hidden tests the seeds in `lessons.feedback.HIDDEN_SEEDS`. Right answers are computed (with
quatlib or from identities), not stored, except the letters of the multiple-choice questions.
"""
