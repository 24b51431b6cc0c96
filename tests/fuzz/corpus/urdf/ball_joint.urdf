<robot name="r"><link name="base"/><link name="arm"/><joint name="j" type="ball"><parent link="base"/><child link="arm"/></joint></robot>
