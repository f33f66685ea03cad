# The project's own tests (instructor repository only).
