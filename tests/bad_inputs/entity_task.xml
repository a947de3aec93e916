<?xml version="1.0"?>
<!DOCTYPE task [
  <!ENTITY big "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx">
]>
<task name="&big;&big;&big;&big;&big;&big;&big;&big;&big;&big;&big;&big;&big;&big;&big;&big;">
  <skill type="pick" Object="skiros:Product-9"/>
</task>
