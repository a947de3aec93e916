<!-- Stow the cup where the launch configuration says: run it with the configuration file stow.yaml beside it. -->
<task name="stow_the_cup">
  <skill type="stow" Object="skiros:Product-9" Gripper="rparts:GripperEffector-5"/>
</task>
