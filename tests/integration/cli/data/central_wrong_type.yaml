# robots must be a list of maps
robots: robot1
