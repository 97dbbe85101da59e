# Sources of engine/eval are added here.
