"""`shaderdbg serve`: a lab session in the browser over the same library calls as the command line."""
