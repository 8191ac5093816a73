## Time stamped drive command for robots with Ackermann steering.
#  $Id$

Header          header
AckermannDrive  drive
