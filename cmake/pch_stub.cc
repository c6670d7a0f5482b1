// Compiled only to produce the precompiled header (cmake/IflPch.cmake).
