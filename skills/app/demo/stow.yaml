# The launch configuration of stow.xml (docs/launch-checks.md#the-configuration-file).
stow:
  location: skiros:TableSpot-7   # where the stow skill places the cup (a skiros:Location of the scene)
  release: place                 # place | hold
