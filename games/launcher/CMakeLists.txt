# Launcher comes later in this file; placeholder so the games folder configures.
