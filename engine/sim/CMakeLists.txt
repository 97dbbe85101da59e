# Sources of engine/sim are added here.
