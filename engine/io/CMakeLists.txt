# Sources of engine/io are added here.
